#pragma once
// One run of a batch (paper Sec. IV): a seeded sequence of problems solved in order against
// one schema database that starts empty, in a folder of its own. Every finished problem is
// durable before the next starts: the database is checkpointed (a consistent copy, fsync'd and
// renamed into place), then the problem's rows are appended and fsync'd. A run killed at any
// moment resumes from its folder, redoing at most the problem that was in progress, and ends
// with the same rows as a run never interrupted. The database before every problem that had a
// failure is kept too (checkpoints/after_problem_{p-1}), so that `octamp report` can replay
// that problem as it ran.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/execution/execution_report.hpp"
#include "experiments/batch/batch_config.hpp"
#include "sim/execution/execution_loop.hpp"
#include "sim/scenario/task_scene.hpp"

namespace octamp::experiments {

/// Files of one run's folder.
struct RunFolder {
  std::filesystem::path dir;
  [[nodiscard]] std::filesystem::path problems() const { return dir / "problems.csv"; }
  [[nodiscard]] std::filesystem::path actions() const { return dir / "actions.csv"; }
  [[nodiscard]] std::filesystem::path plans() const { return dir / "plans.csv"; }
  [[nodiscard]] std::filesystem::path database() const { return dir / "schemata.sqlite"; }
  [[nodiscard]] std::filesystem::path checkpoint(int problem) const;
};

/// Called after each finished problem, e.g. to render its contact sheet.
using ProblemObserver = std::function<void(int problem, const execution::ProblemReport&)>;
/// The per-action observer for a problem (empty: none), e.g. snapshots of the first problems.
using StepObserverFor = std::function<sim::StepObserver(int problem)>;

/// A run: `config.problems` problems of run `run`, written to `folder`.
class BatchRun {
 public:
  /// `keying`, when set, keys the schemata in place of config.mode (which is then its name).
  BatchRun(const sim::TaskScene& scene, experiments::BatchConfig config, int run, RunFolder folder,
           execution::CustomKeying keying = {});

  /// Problems already complete in the folder. Cleans what a kill left behind: a row cut short,
  /// action and plan rows of the unfinished problem, newer checkpoints.
  /// @throws experiments::CsvError / FileError when the folder's tables are not this run's.
  int prepare();

  /// Solves the problems not yet done, each made durable as it finishes.
  /// @throws schemadb::SchemaDatabaseError, experiments::FileError (disk full, unwritable folder).
  void finish(const ProblemObserver& observer = {}, const StepObserverFor& steps = {});

 private:
  const sim::TaskScene* scene_;
  experiments::BatchConfig config_;
  int run_;
  RunFolder folder_;
  execution::CustomKeying keying_;
  int done_ = -1;
  std::vector<bool> failed_;  ///< per finished problem: whether it had a failure
};

}  // namespace octamp::experiments
