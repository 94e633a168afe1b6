// The octamp command line parsed and run in the calling process: what `main` runs, and what the
// Python module runs for each call, so that both take the same options, print the same messages
// and give the same exit codes.
#include "app/command_line.hpp"

#include <exception>
#include <iostream>
#include <string>
#include <string_view>

#include "app/commands.hpp"
#include "core/installation/build_version.hpp"
#include "core/installation/data_location.hpp"

namespace octamp::app {


namespace {

std::string version_text() {
  std::string text = "octamp " + installation::project_version();
  if (const std::string commit = installation::git_commit(); !commit.empty()) text += "\ncommit " + commit;
  try {
    const installation::DataLocation data = installation::locate_data();
    text += "\ndata " + data.root.string() + " (" + data.found_by + ")";
  } catch (const octamp::installation::DataNotFound& e) {
    text += "\ndata not found: " + std::string(e.what());
  }
  return text;
}

}  // namespace

int apply_data_dir(int argc, char** argv) {
  int i = 1;
  while (i < argc) {
    const std::string_view a = argv[i];
    if (a == "--data-dir" && i + 1 < argc) {
      installation::set_data_dir(argv[i + 1]);
      i += 2;
    } else if (a.starts_with("--data-dir=")) {
      installation::set_data_dir(std::string(a.substr(11)));
      i += 1;
    } else {
      break;
    }
  }
  return i;
}

int run_command_line(int argc, char** argv, [[maybe_unused]] const CommandHooks& hooks) {
  (void)apply_data_dir(argc, argv);
  CLI::App app{"octamp — object-centered task and motion planning testbed (MuJoCo reproduction of\n"
               "\"Manipulation Planning Using Object-Centered Predicates and Hierarchical Decomposition\n"
               "of Contextual Actions\"). Exit codes: 0 ok, 2 usage, 3 scene differs from the intended state,\n"
               "4 simulation diverged, 5 execution failed, 6 missing demonstration (teacher off), 7 results could not be written, 8 folder or database in use by another octamp,\n12 no plan exists, 23 limit reached, 31 bad input, 1 internal error."};
  app.name("octamp");  // also when run as octamp-sim, which octamp hands its MuJoCo subcommands to
  app.require_subcommand(1);
  // read by apply_data_dir before parsing, so that it holds for every subcommand and for
  // octamp-sim, which receives the same arguments; declared here for --help and validation
  static std::string data_dir_argument;
  app.add_option("--data-dir", data_dir_argument, "folder holding models/ and scenarios/ (default: $OCTAMP_DATA_DIR, else share/octamp "
                               "beside the executable)")
      ->type_name("DIR");
  app.set_version_flag("--version", version_text, "print the version, the git commit and where data is read from");
  int exit_code = kSuccess;
  add_planning_commands(app, exit_code);
#if defined(OCTAMP_WITH_SIM)
  add_scene_commands(app, exit_code);
  add_render_commands(app, exit_code);
  add_solve_command(app, exit_code, hooks);
  add_batch_commands(app, exit_code, hooks);
  add_disturb_command(app, exit_code);
  add_report_command(app, exit_code);
#elif defined(OCTAMP_SIM_SIBLING)
  // listed for --help; main hands these commands to octamp-sim before parsing
  app.add_subcommand("scene", "Realise a seeded random initial state in MuJoCo and print the state read back (octamp scene --help)")
      ->allow_extras();
  app.add_subcommand("states", "Write a task's symbolic initial states as PDDL problems (octamp states --help)")->allow_extras();
  app.add_subcommand("render", "Render a task's settled random scenario to a PNG, headless (octamp render --help)")
      ->allow_extras();
  app.add_subcommand("solve", "Realise, plan and execute a seeded problem through action contexts (octamp solve --help)")
      ->allow_extras();
  app.add_subcommand("run", "Run an experiment batch: runs × problems from empty databases (octamp run --help)")->allow_extras();
  app.add_subcommand("compare", "SA vs AC on the same problems, paper Table III (octamp compare --help)")->allow_extras();
  app.add_subcommand("disturb", "Objects slid or knocked as the hand comes: success against the size (octamp disturb --help)")
      ->allow_extras();
  app.add_subcommand("report", "A static HTML page of a batch or comparison folder, with videos of its failures (octamp report --help)")
      ->allow_extras();
  app.add_subcommand("merge", "Join the shard folders of a batch run with --shard I/N (octamp merge --help)")->allow_extras();
  app.add_subcommand("timing", "Fig. 7 and grounding timings from batch folders (octamp timing --help)")->allow_extras();
  app.add_subcommand("plot", "Redraw a batch folder's figures (octamp plot --help)")->allow_extras();
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kUsageError;
  } catch (const octamp::UsageError& e) {
    // thrown where a command finds it; the message names the command
    std::cerr << e.what() << "\n";
    return kUsageError;
  } catch (const octamp::installation::DataNotFound& e) {
    std::cerr << "octamp: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "octamp: internal error: " << e.what() << "\n";
    return kInternalError;
  }
  return exit_code;
}

}  // namespace octamp::app
