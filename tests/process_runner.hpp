#pragma once
// Runs a program (the octamp executable under test, or a tool) as a separate process, as a user
// would, and captures its output (stdout and stderr together) and exit code.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace octamp::test {

struct ProcessResult {
  int code = -1;  ///< exit status, -1 when the process did not exit normally
  std::string out;
};

/// `command 2>&1` through the shell.
inline ProcessResult run_command(const std::string& command) {
  const std::string cmd = command + " 2>&1";
  ProcessResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe)) r.out += buf.data();
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

#ifdef OCTAMP_BINARY
/// `OCTAMP_BINARY args 2>&1`, through the shell (so args may redirect).
inline ProcessResult run_octamp(const std::string& args) { return run_command(std::string(OCTAMP_BINARY) + " " + args); }
#endif

}  // namespace octamp::test
