// octamp: the command line of the object-centered TAMP testbed.
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string_view>

#include "app/commands.hpp"

namespace octamp::app {

std::string data_dir() {
  if (const char* env = std::getenv("OCTAMP_DATA_DIR"); env && *env) return env;
  return OCTAMP_DATA_DIR;
}

namespace {

#if defined(OCTAMP_SIM_SIBLING)
constexpr std::array<std::string_view, 7> kSimCommands = {"scene", "render", "solve", "run", "compare", "timing", "plot"};

/// Runs the MuJoCo subcommand in octamp-sim, the sibling executable, in this process's place.
[[noreturn]] void exec_sim(char** argv) {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::string sibling = (ec ? std::filesystem::path(argv[0]) : self).parent_path() / "octamp-sim";
  argv[0] = const_cast<char*>(sibling.c_str());
  execv(sibling.c_str(), argv);
  std::cerr << "octamp: cannot run " << sibling << " for '" << argv[1] << "': " << std::strerror(errno) << "\n";
  std::exit(kInternalError);
}
#endif

}  // namespace

}  // namespace octamp::app

int main(int argc, char** argv) {
  using namespace octamp::app;
#if defined(OCTAMP_SIM_SIBLING)
  if (argc > 1)
    for (std::string_view c : kSimCommands)
      if (c == argv[1]) exec_sim(argv);
#endif
  CLI::App app{"octamp — object-centered task and motion planning testbed (MuJoCo reproduction of\n"
               "\"Manipulation Planning Using Object-Centered Predicates and Hierarchical Decomposition\n"
               "of Contextual Actions\"). Exit codes: 0 ok, 2 usage, 3 scene differs from the intended state,\n"
               "4 simulation diverged, 5 execution failed, 6 missing demonstration (teacher off), 7 results could not be written, 12 no plan exists, 23 limit reached, 31 bad input, 1 internal error."};
  app.name("octamp");  // also when run as octamp-sim, which octamp hands its MuJoCo subcommands to
  app.require_subcommand(1);
  int exit_code = kSuccess;
  add_planning_commands(app, exit_code);
#if defined(OCTAMP_WITH_SIM)
  add_scene_commands(app, exit_code);
  add_render_commands(app, exit_code);
  add_solve_command(app, exit_code);
  add_batch_commands(app, exit_code);
#elif defined(OCTAMP_SIM_SIBLING)
  // listed for --help; the arguments never reach here (exec_sim above)
  app.add_subcommand("scene", "Realise a seeded random initial state in MuJoCo and print the state read back (octamp scene --help)")
      ->allow_extras();
  app.add_subcommand("render", "Render a task's settled random scenario to a PNG, headless (octamp render --help)")
      ->allow_extras();
  app.add_subcommand("solve", "Realise, plan and execute a seeded problem through action contexts (octamp solve --help)")
      ->allow_extras();
  app.add_subcommand("run", "Run an experiment batch: runs × problems from empty databases (octamp run --help)")->allow_extras();
  app.add_subcommand("compare", "SA vs AC on the same problems, paper Table III (octamp compare --help)")->allow_extras();
  app.add_subcommand("timing", "Fig. 7 and grounding timings from batch folders (octamp timing --help)")->allow_extras();
  app.add_subcommand("plot", "Redraw a batch folder's figures (octamp plot --help)")->allow_extras();
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kUsageError;
  } catch (const std::exception& e) {
    std::cerr << "octamp: internal error: " << e.what() << "\n";
    return kInternalError;
  }
  return exit_code;
}
