#pragma once
// The disturbance experiment's tables (`octamp disturb`): for each key mode, way of meeting a
// disturbance and disturbance size, what its batch came to — problems disturbed, displacement
// the physics realised, solved, plans without failure, failures by cause, replans, the extra
// simulated time against the undisturbed batch of the same mode and handling.

#include <string>
#include <utility>
#include <vector>

#include "experiments/batch/batch_tables.hpp"
#include "experiments/batch/comparison.hpp"

namespace octamp::experiments {

/// A way execution meets a disturbance: when a stored motion reads its target's pose
/// (`player.follow_target`) and whether a failure is replanned from.
struct DisturbanceHandling {
  std::string name;           ///< "none", "adapt", "replan", "adapt+replan", "segment", "segment+replan"
  /// schema_start (play on as started), continuous (adapt, paper Fig. 9) or segment_start
  /// (octamp's default: each segment starts from the target's pose then)
  std::string follow_target;
  bool replan = false;        ///< false: a failure ends the problem
};

/// The handlings: the four of the experiment, then octamp's default way of reading the target
/// with and without replanning.
[[nodiscard]] const std::vector<DisturbanceHandling>& disturbance_handlings();
/// The handling called `name`. @throws std::invalid_argument listing the names.
[[nodiscard]] const DisturbanceHandling& disturbance_handling(const std::string& name);

/// What one batch of the experiment came to.
struct DisturbanceCell {
  std::string kind = "slide";  ///< "slide" or "knock" (disturbance.kind)
  std::string mode;
  std::string handling;
  double size_m = 0.0;
  int problems = 0;
  int disturbed = 0;             ///< problems whose disturbance happened (the hand came near its object)
  double moved_mm_mean = -1.0;   ///< mean displacement realised over those (-1: none)
  int solved = 0;
  int clean = 0;                 ///< problems without any failure
  int disturbed_solved = 0;      ///< the same among the disturbed problems
  int disturbed_clean = 0;
  int failures = 0;
  int replans = 0;
  double sim_s_mean = 0.0;
  /// mean simulated time over the batch of the same mode and handling at size 0 (undisturbed);
  /// NaN when there is no such batch
  double extra_sim_s = 0.0;
  std::vector<std::pair<std::string, int>> causes;  ///< cause_category() counts, most frequent first
};

/// One batch's cell from its problems and its failed actions.
[[nodiscard]] DisturbanceCell disturbance_cell(std::string mode, std::string handling, double size_m,
                                               const std::vector<ProblemRow>& problems,
                                               const std::vector<FailedAction>& failures);

/// Sets each cell's extra_sim_s from the size-0 cell of its mode and handling.
void set_extra_time(std::vector<DisturbanceCell>& cells);

/// disturbances.csv: one row per cell.
[[nodiscard]] std::string disturbance_csv(const std::vector<DisturbanceCell>& cells);
/// The same as Markdown, one table per mode.
[[nodiscard]] std::string disturbance_markdown(const std::vector<DisturbanceCell>& cells);
/// disturbance_causes.csv: mode, handling, size_m, cause, count.
[[nodiscard]] std::string disturbance_causes_csv(const std::vector<DisturbanceCell>& cells);

}  // namespace octamp::experiments
