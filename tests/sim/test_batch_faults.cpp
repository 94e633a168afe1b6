// Faults in long work (issue 11): a batch killed with SIGKILL at 20 random moments always
// resumes to the tables of an uninterrupted batch with every database intact and no finished
// problem redone; a full disk stops it with a clear error and no half-written file; a second
// octamp on a folder being written is refused.
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <string>
#include <thread>

#include "tests/sim/batch_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace octamp::test;

ProcessResult run(const std::string& args) { return run_octamp(args); }

std::string integrity(const fs::path& db) {
  sqlite3* h = nullptr;
  if (sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(h);
    return "cannot open";
  }
  std::string result;
  sqlite3_exec(
      h, "PRAGMA integrity_check",
      [](void* out, int, char** values, char**) {
        *static_cast<std::string*>(out) += values[0] ? values[0] : "";
        return 0;
      },
      &result, nullptr);
  sqlite3_close(h);
  return result;
}

/// The text of a table up to its last complete line: what a kill cannot have torn.
std::string complete_lines(const fs::path& csv) {
  const std::string text = bytes(csv);
  const auto end = text.rfind('\n');
  return end == std::string::npos ? "" : text.substr(0, end + 1);
}

}  // namespace

TEST(BatchFaults, TwentyKillsAtRandomMomentsThenResumeGiveTheUninterruptedTables) {
  const std::string args = "run --task stacking --runs 2 --problems 2 --seed 11 --jobs 2 --out ";
  const fs::path reference = fresh("reference");
  ASSERT_EQ(run(args + reference.string()).code, 0);
  std::mt19937_64 rng(20261216);  // the kill moments are recorded by this seed
  std::uniform_int_distribution<int> delay_ms(30, 2500);
  int finished_first = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const int delay = delay_ms(rng);
    SCOPED_TRACE("trial " + std::to_string(trial) + ": SIGKILL after " + std::to_string(delay) + " ms");
    const fs::path dir = fresh("killed" + std::to_string(trial));
    const pid_t pid = start_octamp_group("exec " + std::string(OCTAMP_BINARY) + " " + args + dir.string());
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay));
    kill(-pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFEXITED(status)) ++finished_first;
    // what the kill left complete must survive the resume byte for byte: no finished problem
    // is redone (its wall_s would differ) and nothing before it is rewritten
    std::vector<std::string> before;
    for (const char* r : {"run_000", "run_001"}) before.push_back(complete_lines(dir / "runs" / r / "problems.csv"));
    const ProcessResult resumed = run(args + dir.string() + " --resume");
    ASSERT_EQ(resumed.code, 0) << resumed.out;
    expect_same_tables(reference, dir);
    int k = 0;
    for (const char* r : {"run_000", "run_001"}) {
      const fs::path run_dir = dir / "runs" / r;
      EXPECT_EQ(bytes(run_dir / "problems.csv").rfind(before[static_cast<std::size_t>(k++)], 0), 0u) << r;
      EXPECT_EQ(integrity(run_dir / "schemata.sqlite"), "ok") << r;
      for (const auto& e : fs::directory_iterator(run_dir / "checkpoints")) {
        EXPECT_EQ(e.path().extension(), ".sqlite") << e.path() << " left behind";
        EXPECT_EQ(integrity(e.path()), "ok") << e.path();
      }
    }
    fs::remove_all(dir);
  }
  // most kills must land inside the batch, or the test shows nothing
  EXPECT_LE(finished_first, 6);
}

TEST(BatchFaults, AFullDiskStopsTheBatchWithAClearErrorAndLosesNoRow) {
  const std::string args = "run --task stacking --runs 1 --problems 3 --seed 12 --jobs 1 --out ";
  const fs::path reference = fresh("disk-reference"), dir = fresh("disk-full");
  ASSERT_EQ(run(args + reference.string()).code, 0);
  // files may not grow past 64 KiB (the database outgrows it within the three problems); the
  // signal a write past the limit raises is ignored, so the write fails with EFBIG as on a
  // full disk
  const ProcessResult full = run_command("bash -c \"ulimit -f 64; trap '' XFSZ; exec " + std::string(OCTAMP_BINARY) +
                                         " " + args + dir.string() + "\"");
  EXPECT_EQ(full.code, 7) << full.out;
  EXPECT_NE(full.out.find("every problem finished so far is stored"), std::string::npos) << full.out;
  EXPECT_NE(full.out.find("is the disk full, a file-size limit reached"), std::string::npos) << full.out;
  const int done = rows_in(dir / "runs/run_000/problems.csv");
  EXPECT_LT(done, 3) << full.out;
  // every row there is whole, and no temporary file is left
  EXPECT_EQ(complete_lines(dir / "runs/run_000/problems.csv"), bytes(dir / "runs/run_000/problems.csv"));
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_NE(e.path().extension(), ".tmp") << e.path() << " left behind";
  // with room again, --resume finishes it as if nothing happened
  const ProcessResult resumed = run(args + dir.string() + " --resume");
  ASSERT_EQ(resumed.code, 0) << resumed.out;
  expect_same_tables(reference, dir);
}

TEST(BatchFaults, ASecondOctampOnAFolderBeingWrittenIsRefused) {
  const fs::path dir = fresh("locked");
  const std::string args = "run --task stacking --runs 2 --problems 3 --seed 13 --jobs 1 --out " + dir.string();
  const pid_t first = start_octamp_group("exec " + std::string(OCTAMP_BINARY) + " " + args);
  ASSERT_GT(first, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(dir / "batch.json") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const ProcessResult second = run(args + " --resume");
  EXPECT_EQ(second.code, 2) << second.out;
  EXPECT_NE(second.out.find("is being written by another octamp (pid " + std::to_string(first) + ")"), std::string::npos)
      << second.out;
  int status = 0;
  waitpid(first, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "the first batch was disturbed";
  EXPECT_EQ(rows_in(dir / "problems.csv"), 6);
  // once it is done the folder is free again
  EXPECT_EQ(run(args + " --resume").code, 0);
}
