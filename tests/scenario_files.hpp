#pragma once
// The scenario files the tests run over: the two tasks' and every variant under
// scenarios/variants/, so a new variant is tested without a line of test code.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace octamp::test {

/// scenarios/variants/*/scenario.yaml, relative to the source root, sorted.
inline std::vector<std::string> variant_scenarios() {
  std::vector<std::string> files;
  const std::filesystem::path root = OCTAMP_SOURCE_DIR;
  for (const auto& d : std::filesystem::directory_iterator(root / "scenarios/variants"))
    if (std::filesystem::exists(d.path() / "scenario.yaml"))
      files.push_back(std::filesystem::relative(d.path() / "scenario.yaml", root).string());
  std::sort(files.begin(), files.end());
  return files;
}

/// A test name from a scenario file: its folder's name with '_' for what gtest does not allow.
inline std::string scenario_test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = std::filesystem::path(info.param).parent_path().filename().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

}  // namespace octamp::test
