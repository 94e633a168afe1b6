#pragma once
// Subcommand registration for the octamp CLI. Each group adds its subcommands to the app and
// returns the exit code through the shared ExitCode convention below.

#include <CLI/CLI.hpp>
#include <string>

namespace octamp::app {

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

/// Adds plan, validate, states and examples. `exit_code` receives the command's result.
void add_planning_commands(CLI::App& app, int& exit_code);

#ifdef OCTAMP_WITH_SIM
/// Adds scene (the MuJoCo side).
void add_scene_commands(CLI::App& app, int& exit_code);
/// Adds render (headless snapshots; libOSMesa is loaded only when it runs).
void add_render_commands(CLI::App& app, int& exit_code);
/// Adds solve (the execution loop through action contexts).
void add_solve_command(CLI::App& app, int& exit_code);
/// Adds run, compare, timing and plot (the experiment batches and their figures).
void add_batch_commands(CLI::App& app, int& exit_code);
#endif

}  // namespace octamp::app
