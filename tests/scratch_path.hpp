// A temporary file path that belongs to the running test alone.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>

namespace octamp::test {

/// `leaf` inside the temporary directory, prefixed with the process id and the running test's
/// suite and name. ctest runs every test as its own process, two or more at once, so a fixed
/// name such as /tmp/octamp-scenario.yaml lets one test read a file another is rewriting.
inline std::filesystem::path scratch_path(const std::string& leaf) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string tag = info != nullptr ? std::string(info->test_suite_name()) + "." + info->name() : "no-test";
  std::replace(tag.begin(), tag.end(), '/', '_');  // parameterised names contain '/'
  return std::filesystem::path(::testing::TempDir()) /
         ("octamp-" + std::to_string(::getpid()) + "-" + tag + "-" + leaf);
}

}  // namespace octamp::test
