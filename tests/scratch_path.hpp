// A temporary folder that belongs to the running test alone and is removed when it ends.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>

namespace octamp::test {

namespace detail {

/// The folders made so far: the running test's, and one made outside any test (in a suite's
/// set-up, say), which lives until the program ends.
struct MadeFolders {
  std::optional<std::filesystem::path> test;
  std::optional<std::filesystem::path> program;
};
inline MadeFolders& made_folders() {
  static MadeFolders folders;
  return folders;
}

inline void remove_folder(std::optional<std::filesystem::path>& folder) {
  if (!folder) return;
  std::error_code ignored;
  std::filesystem::remove_all(*folder, ignored);
  folder.reset();
}

/// Removes each folder, with everything in it, when its test (or the program) ends, whether it
/// passed or failed.
class FolderRemover : public ::testing::EmptyTestEventListener {
  void OnTestEnd(const ::testing::TestInfo&) override { remove_folder(made_folders().test); }
  void OnTestProgramEnd(const ::testing::UnitTest&) override {
    remove_folder(made_folders().test);
    remove_folder(made_folders().program);
  }
};

// registered before main() runs, in every test program that includes this header (gtest owns it)
inline const bool folder_remover_registered = [] {
  ::testing::UnitTest::GetInstance()->listeners().Append(new FolderRemover);
  return true;
}();

}  // namespace detail

/// The running test's own folder in the temporary directory, made on first use and removed when
/// the test ends. ctest runs every test as its own process, two or more at once, so the name
/// holds the process id and the test's suite and name.
inline std::filesystem::path test_folder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string tag = info != nullptr ? std::string(info->test_suite_name()) + "." + info->name() : "no-test";
  std::replace(tag.begin(), tag.end(), '/', '_');  // parameterised names contain '/'
  const std::filesystem::path folder =
      std::filesystem::path(::testing::TempDir()) / ("octamp-" + std::to_string(::getpid()) + "-" + tag);
  std::filesystem::create_directories(folder);
  (info != nullptr ? detail::made_folders().test : detail::made_folders().program) = folder;
  return folder;
}

/// `leaf` inside the running test's own folder (test_folder()).
inline std::filesystem::path scratch_path(const std::string& leaf) { return test_folder() / leaf; }

}  // namespace octamp::test
