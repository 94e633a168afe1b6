// octamp: the command line of the object-centered TAMP testbed.
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string_view>

#include "app/command_line.hpp"
#include "core/installation/exit_code.hpp"

namespace octamp::app {

namespace {

#if defined(OCTAMP_SIM_SIBLING)
constexpr std::array<std::string_view, 11> kSimCommands = {"scene",   "states", "render", "solve",  "run",   "compare",
                                                            "disturb", "report", "merge",  "timing", "plot"};

/// Runs the MuJoCo subcommand in octamp-sim, the sibling executable, in this process's place.
[[noreturn]] void exec_sim(char** argv, std::string_view command) {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::string sibling = (ec ? std::filesystem::path(argv[0]) : self).parent_path() / "octamp-sim";
  argv[0] = const_cast<char*>(sibling.c_str());
  execv(sibling.c_str(), argv);
  std::cerr << "octamp: cannot run " << sibling << " for '" << command << "': " << std::strerror(errno) << "\n";
  std::exit(kInternalError);
}
#endif

}  // namespace

}  // namespace octamp::app

int main(int argc, char** argv) {
  using namespace octamp;
  using namespace octamp::app;
  [[maybe_unused]] const int command = apply_data_dir(argc, argv);
#if defined(OCTAMP_SIM_SIBLING)
  if (command < argc)
    for (std::string_view c : kSimCommands)
      if (c == argv[command]) exec_sim(argv, c);
#endif
  return run_command_line(argc, argv);
}
