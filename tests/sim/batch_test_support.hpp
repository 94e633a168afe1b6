#pragma once
// Helpers of the batch tests (test_cli_batch, test_batch_faults): fresh folders, tables compared
// with the clock's columns blanked, and a batch started in a process group of its own so a test
// can kill it, parent and runs, with SIGKILL.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <fcntl.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include "experiments/batch/csv_table.hpp"
#include "tests/process_runner.hpp"
#include "tests/scratch_path.hpp"

namespace octamp::test {

namespace fs = std::filesystem;

inline std::string bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

/// The running test's own scratch folder `name`, empty.
inline fs::path fresh(const std::string& name) {
  const fs::path p = scratch_path(name);
  fs::remove_all(p);
  return p;
}

/// A table with the columns the clock measures blanked: everything else is a function of the
/// batch configuration and must match exactly.
inline std::string without_clock_columns(const fs::path& path) {
  const auto t = experiments::read_csv(path.string());
  static const std::set<std::string> clock{"plan_ms", "wall_s", "query_ms", "traversal_ms", "trajectory_ms"};
  std::string out;
  for (const auto& h : t.header) out += h + ",";
  out += "\n";
  for (const auto& r : t.rows) {
    for (std::size_t i = 0; i < r.size(); ++i) out += (clock.count(t.header[i]) ? std::string("~") : r[i]) + ",";
    out += "\n";
  }
  return out;
}

inline void expect_same_tables(const fs::path& a, const fs::path& b) {
  for (const char* t : {"problems.csv", "actions.csv", "plans.csv"}) {
    ASSERT_TRUE(fs::exists(a / t) && fs::exists(b / t)) << t;
    EXPECT_EQ(without_clock_columns(a / t), without_clock_columns(b / t)) << t;
  }
  EXPECT_EQ(bytes(a / "per_problem.csv"), bytes(b / "per_problem.csv"));
}

/// Complete rows of a CSV table (0 when absent or being written).
inline int rows_in(const fs::path& csv) {
  if (!fs::exists(csv)) return 0;
  try {
    return static_cast<int>(experiments::read_csv(csv.string(), true).rows.size());
  } catch (const std::exception&) {
    return 0;
  }
}

#ifdef OCTAMP_BINARY
/// Starts `octamp ARGS` (through sh, so ARGS may set limits first) in a process group of its
/// own, output discarded; the group's id is the returned pid.
inline pid_t start_octamp_group(const std::string& shell_command) {
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execl("/bin/bash", "bash", "-c", shell_command.c_str(), nullptr);
    _exit(127);
  }
  if (pid > 0) setpgid(pid, pid);
  return pid;
}
#endif

}  // namespace octamp::test
