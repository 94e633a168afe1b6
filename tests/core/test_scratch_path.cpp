// The running test's own temporary folder (tests/scratch_path.hpp) is gone once the test ends,
// whether it passed or failed: a test run leaves nothing behind in the temporary directory.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "tests/process_runner.hpp"
#include "tests/scratch_path.hpp"

namespace {

namespace fs = std::filesystem;

// The two helpers below are run (as disabled tests, so only on request) by the test after them,
// in a process of their own: each writes a file in its folder and prints the folder.
void write_and_print() {
  const fs::path file = octamp::test::scratch_path("note.txt");
  std::ofstream(file) << "written by the test\n";
  ASSERT_TRUE(fs::exists(file));
  std::cout << "folder: " << file.parent_path().string() << "\n";
}

TEST(ScratchFolder, DISABLED_WriteThenPass) { write_and_print(); }

TEST(ScratchFolder, DISABLED_WriteThenFail) {
  write_and_print();
  ADD_FAILURE() << "fails on purpose";
}

std::string folder_printed_by(const std::string& helper, int expected_code) {
  const octamp::test::ProcessResult r = octamp::test::run_command(
      fs::read_symlink("/proc/self/exe").string() + " --gtest_also_run_disabled_tests --gtest_filter=ScratchFolder." +
      helper);
  EXPECT_EQ(r.code, expected_code) << r.out;
  const auto at = r.out.find("folder: ");
  if (at == std::string::npos) {
    ADD_FAILURE() << "no folder printed: " << r.out;
    return {};
  }
  return r.out.substr(at + 8, r.out.find('\n', at) - at - 8);
}

TEST(ScratchFolder, IsRemovedWhenItsTestEnds) {
  for (const auto& [helper, code] : {std::pair{"DISABLED_WriteThenPass", 0}, std::pair{"DISABLED_WriteThenFail", 1}}) {
    SCOPED_TRACE(helper);
    const std::string folder = folder_printed_by(helper, code);
    ASSERT_FALSE(folder.empty());
    EXPECT_NE(fs::path(folder).filename().string().find(helper), std::string::npos)
        << folder << ": the test's own folder, named by the test";
    EXPECT_FALSE(fs::exists(folder)) << folder << " was left behind";
  }
}

}  // namespace
