#pragma once
// The exit codes every octamp program shares (Fast Downward's style of fixed ranges), and the
// one exception a usage error travels as from where it is found to the one place that turns
// it into exit 2. Header-only: the planner-only `octamp` uses it without octamp::core.

#include <stdexcept>

namespace octamp {

/// Process exit codes, in Fast Downward's style of fixed ranges.
enum ExitCode : int {
  kSuccess = 0,
  kInternalError = 1,
  kUsageError = 2,
  kSceneMismatch = 3,  ///< the settled scene is not the intended symbolic state
  kSimulationFailure = 4,  ///< the physics diverged
  kExecutionFailed = 5,    ///< a plan was found but its execution did not reach the goal
  kMissingDemonstration = 6,  ///< an unknown action context with the teacher switched off
  kOutputError = 7,           ///< results could not be written (disk full, unwritable folder)
  kBusy = 8,                  ///< the batch folder or schema database is in use by another octamp process
  kNoPlan = 12,        ///< the problem is proved unsolvable
  kLimitReached = 23,  ///< a node or time limit ended the search
  kBadInput = 31,      ///< malformed or inconsistent input file
};

/// A usage error (a bad option value, a folder that cannot take the batch), thrown where it is
/// found; the command line prints the message and exits with kUsageError.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace octamp
