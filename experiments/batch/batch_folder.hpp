#pragma once
// A batch's folder: batch.json, one folder per run, and the tables merged from the runs'. What
// `run`, `compare`, `merge`, `timing` and `plot` read and write, in one place.

#include <filesystem>
#include <string>
#include <vector>

#include "experiments/batch/batch_config.hpp"
#include "experiments/batch/batch_summary.hpp"

namespace octamp::experiments {

/// A batch and the folder it is written to.
struct BatchFolder {
  BatchConfig config;
  std::filesystem::path dir;

  /// The folder of run `r`: runs/run_NNN.
  [[nodiscard]] std::filesystem::path run_dir(int r) const;
  /// The runs this folder holds: all of them, or the shard's (run % shards == shard).
  [[nodiscard]] std::vector<int> runs() const;
};

/// Whether `folder.dir` may receive this batch; "" when it may, else why not. Writes nothing.
/// With `resume` the folder must hold the same batch (batch.json equal line by line).
[[nodiscard]] std::string folder_refusal(const BatchFolder& folder, bool resume);

/// The batch's summary, from its merged problems.csv.
/// @throws CsvError when the table does not parse.
[[nodiscard]] BatchSummary summarise_folder(const BatchFolder& folder);

/// The merged problems, actions and plans tables (header once, runs in order) and
/// per_problem.csv of a folder whose runs are all finished, each written atomically.
void merge_tables(const BatchFolder& folder);

/// A finished batch folder given to `timing` or `plot`: its configuration read back.
/// @throws UsageError when it is no batch folder or its batch is unfinished.
[[nodiscard]] BatchFolder read_finished_folder(const std::string& dir);

/// What a finished shard records for the merged summary: its wall time and processes.
[[nodiscard]] std::string shard_json(double elapsed_seconds, int jobs);

/// "0, 4, 8": the runs of a shard.
[[nodiscard]] std::string runs_text(const std::vector<int>& runs);

}  // namespace octamp::experiments
