#pragma once
// What a batch amounts to (paper Figs. 3 and 4): per problem index the mean and standard
// deviation over runs of the accumulated action contexts and of the demonstration ratio, the
// totals, and the one-screen summary next to the paper's values.

#include <string>
#include <vector>

#include "experiments/batch/batch_config.hpp"
#include "experiments/batch/batch_tables.hpp"

namespace octamp::experiments {

/// Mean and standard deviation over the runs at one problem index (0-based).
struct IndexStats {
  int problem = 0;
  int runs = 0;           ///< runs that reached this index
  double acs_mean = 0.0;  ///< action contexts stored after the problem
  double acs_std = 0.0;   ///< sample standard deviation (0 with one run)
  int ratio_runs = 0;     ///< runs whose problem here executed an action: the ratio's sample
  double demo_ratio_mean = 0.0;  ///< demonstrations / executed actions of the problem (0 without ratio_runs)
  double demo_ratio_std = 0.0;
};

/// One run's (one sequence's) totals: what a comparison over several sequences shows the spread of.
struct RunTotals {
  int run = 0;
  int problems = 0;
  int clean = 0;  ///< problems without any failure
  int failures = 0;
  int demonstrations = 0;
  [[nodiscard]] double percent_clean() const { return problems > 0 ? 100.0 * clean / problems : 0.0; }
};

/// Totals and curves of a batch.
struct BatchSummary {
  int problems = 0;        ///< rows summarised
  int solved = 0;
  int clean = 0;           ///< problems without any failure (Table III's "plans without failure")
  int failures = 0;
  int diverged = 0;        ///< problems whose simulation diverged (end "diverged: …")
  int demonstrations = 0;
  int actions = 0;
  int without_actions = 0;  ///< problems that executed no action: left out of the demonstration ratio
  int replans = 0;
  double sim_seconds = 0.0;
  double wall_seconds = 0.0;  ///< summed over problems (CPU-bound, one core each)
  /// First problem index (1-based, as in the paper's figures) from which the mean demonstration
  /// ratio stays below 10 % (indices without a ratio neither break nor start that); 0 when it never does.
  int ratio_below_10_from = 0;
  std::vector<IndexStats> per_problem;
  std::vector<RunTotals> per_run;  ///< in run order
};

/// The paper's values for a task (Sec. IV), shown next to octamp's.
struct PaperValues {
  double acs_after_50 = 0.0;
  int ratio_below_10_after = 0;
};
[[nodiscard]] PaperValues paper_values(const std::string& task);

/// @param problems the batch's problems per run; rows beyond it are ignored.
[[nodiscard]] BatchSummary summarise(const std::vector<ProblemRow>& rows, int problems);

/// per_problem.csv: problem (1-based), runs, acs_mean, acs_std, demo_ratio_mean, demo_ratio_std;
/// the ratio's two fields are empty at an index where no run executed an action.
[[nodiscard]] std::string per_problem_csv(const BatchSummary& summary);

/// summary.json: the configuration, the totals, per problem index the means and deviations.
[[nodiscard]] std::string summary_json(const BatchConfig& config, const BatchSummary& summary, double elapsed_seconds,
                                       int jobs);

/// The one-screen summary, e.g. "stacking, 10 runs × 50 problems: 500/500 solved, ...".
[[nodiscard]] std::string summary_text(const BatchConfig& config, const BatchSummary& summary, double elapsed_seconds,
                                       int jobs);

/// "3 min 12 s", "41.2 s".
[[nodiscard]] std::string duration_text(double seconds);

}  // namespace octamp::experiments
