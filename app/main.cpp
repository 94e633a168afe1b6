// octamp: the command line of the object-centered TAMP testbed.
#include <cstdlib>
#include <exception>
#include <iostream>

#include "app/commands.hpp"

namespace octamp::app {
std::string data_dir() {
  if (const char* env = std::getenv("OCTAMP_DATA_DIR"); env && *env) return env;
  return OCTAMP_DATA_DIR;
}
}  // namespace octamp::app

int main(int argc, char** argv) {
  using namespace octamp::app;
  CLI::App app{"octamp — object-centered task and motion planning testbed (MuJoCo reproduction of\n"
               "\"Manipulation Planning Using Object-Centered Predicates and Hierarchical Decomposition\n"
               "of Contextual Actions\"). Exit codes: 0 ok, 2 usage, 3 scene differs from the intended state,\n"
               "4 simulation diverged, 12 no plan exists, 23 limit reached, 31 bad input, 1 internal error."};
  app.require_subcommand(1);
  int exit_code = kSuccess;
  add_planning_commands(app, exit_code);
#ifdef OCTAMP_WITH_SIM
  add_scene_commands(app, exit_code);
  add_render_commands(app, exit_code);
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
