#pragma once
// Subcommand registration for the octamp CLI. Each group adds its subcommands to the app and
// returns the exit code through the shared ExitCode convention below.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "core/execution/custom_keying.hpp"
#include "core/installation/exit_code.hpp"

namespace octamp::app {

/// What a caller in the same process adds to a command line (the Python module).
struct CommandHooks {
  /// A keying of one's own for `solve`, `run` and `compare`: its name is accepted as --mode.
  execution::CustomKeying keying;

  /// The names --mode accepts: the built-in keyings and the hook's.
  [[nodiscard]] std::vector<std::string> mode_choices() const;
  /// The hook when `mode` names it, else none (a built-in keying is resolved by its name).
  [[nodiscard]] execution::CustomKeying keying_for(const std::string& mode) const;
};

/// --mode's help: every built-in keying and what its key is made of.
[[nodiscard]] std::string mode_help();

/// Adds plan, validate and examples. `exit_code` receives the command's result.
void add_planning_commands(CLI::App& app, int& exit_code);

#ifdef OCTAMP_WITH_SIM
/// Adds scene (the MuJoCo side) and states (a scenario's initial states).
void add_scene_commands(CLI::App& app, int& exit_code);
/// Adds render (headless snapshots; libOSMesa is loaded only when it runs).
void add_render_commands(CLI::App& app, int& exit_code);
/// Adds solve (the execution loop through action contexts).
void add_solve_command(CLI::App& app, int& exit_code, const CommandHooks& hooks = {});
/// Adds run, compare, timing and plot (the experiment batches and their figures).
void add_batch_commands(CLI::App& app, int& exit_code, const CommandHooks& hooks = {});
/// Adds disturb (the disturbance experiment).
void add_disturb_command(CLI::App& app, int& exit_code);

/// How `octamp report` replays and renders.
struct ReportOptions {
  std::string out;  ///< the page's folder ("": DIR/report)
  int jobs = 0;     ///< replay processes (0: the cores)
  int width = 480;
  int height = 360;
  double fps = 12.0;
  bool videos = true;
};
/// Adds report (the HTML page of a batch or comparison folder).
void add_report_command(CLI::App& app, int& exit_code);
/// Writes the report of `dir` and returns the exit code (what run and compare --report call).
int run_report(const std::filesystem::path& dir, ReportOptions options);
#endif

}  // namespace octamp::app
