#pragma once
// Runs batches: every run of every batch in a child process of its own (at most `jobs` at a
// time), each durable after every problem, with the progress on stdout; then the runs' tables
// merged into each batch folder. What `octamp run` and `octamp compare` execute.

#include <string>
#include <vector>

#include "core/execution/custom_keying.hpp"
#include "experiments/batch/batch_folder.hpp"

namespace octamp::experiments {

/// How batches are executed.
struct ExecutionOptions {
  int jobs = 1;          ///< processes
  bool resume = false;   ///< continue the batches their folders hold
  int snapshots = 0;     ///< contact sheets (Fig. 5) of the first K problems of run 0
  std::string command;   ///< "run" or "compare": the prefix of every message
  /// A keying of one's own (the Python module's hook). It lives in this process, so the runs
  /// are executed here one after another instead of in child processes.
  execution::CustomKeying keying;
};

/// The number of cores (1 when unknown): the default for --jobs.
[[nodiscard]] int default_jobs();

/// Runs every batch's runs and merges each batch's tables. Returns the exit code (kSuccess,
/// kBusy, kOutputError, or the first failed run's); failures are printed on stderr, and what
/// every finished problem wrote stays for --resume.
/// @throws UsageError when a folder cannot take its batch (folder_refusal);
/// installation::Interrupted on an interrupt request (what finished stays for --resume).
[[nodiscard]] int execute_batches(const std::vector<BatchFolder>& batches, const ExecutionOptions& options);

}  // namespace octamp::experiments
