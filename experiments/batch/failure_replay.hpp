#pragma once
// A batch problem that had a failure, executed again as it ran in the batch (the database it
// started from, its teacher, settings and disturbance), to be seen: a contact sheet of every
// action and a short video of each failed one. What `octamp report` shows for each failure.

#include <filesystem>
#include <string>
#include <vector>

#include "experiments/batch/batch_folder.hpp"
#include "experiments/batch/batch_report.hpp"

namespace octamp::experiments {

/// How the replay's frames look.
struct ReplayMedia {
  int width = 480;
  int height = 360;
  double frames_per_second = 12.0;  ///< of simulated time
  bool videos = true;               ///< false: the contact sheet only
};

/// What a replay wrote and whether it ran as the batch did.
struct ReplayOutcome {
  std::string contact_sheet;               ///< file name in the output folder ("" none)
  std::vector<std::string> videos;         ///< per FailedProblem::failures entry: mp4 file name, "" when none
  std::vector<std::string> posters;        ///< per entry: the clip's last frame (PNG), "" when none
  bool reproduced = false;                 ///< the same actions with the same outcomes as the batch's rows
  std::string difference;                  ///< when not reproduced: the first action that differs
  std::string database;                    ///< how the starting database was had
};

/// Replays `p` of `batch` into `out` (created): restores the database it started from (the
/// checkpoint the batch kept, an empty one for a run's first problem, or else rebuilt by running
/// the run's earlier problems again in `out`), solves the problem with the batch's settings and a
/// teacher seeded as in the batch, and renders. Writes `replay.json` (the outcome) too.
/// @throws what solving and rendering throw (sim::RenderError, sim::DivergenceError …).
ReplayOutcome replay_failed_problem(const BatchFolder& batch, const FailedProblem& p, const std::filesystem::path& out,
                                    const ReplayMedia& media);

}  // namespace octamp::experiments
