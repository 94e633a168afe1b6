#include "experiments/batch/process_pool.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>

#include "core/installation/interruption.hpp"

namespace octamp::experiments {

std::vector<int> run_in_processes(int count, int jobs, const std::function<int(int)>& work,
                                  const std::function<void()>& poll) {
  std::vector<int> codes(static_cast<std::size_t>(count), 0);
  std::map<pid_t, int> running;
  int next = 0;
  while (next < count || !running.empty()) {
    while (next < count && static_cast<int>(running.size()) < jobs) {
      std::cout.flush();
      std::cerr.flush();
      std::fflush(nullptr);  // a child must not print the parent's buffered output again
      const pid_t pid = ::fork();
      if (pid < 0) throw std::runtime_error(std::string("cannot start a process: ") + std::strerror(errno));
      if (pid == 0) {
        // an embedding's own SIGINT handler (the Python module's) is not the child's: Ctrl-C
        // ends a run's process, as it does under the command line
        ::signal(SIGINT, SIG_DFL);
        int code = 1;
        try {
          code = work(next);
        } catch (const std::exception& e) {
          std::cerr << e.what() << "\n";
        } catch (...) {
          std::cerr << "unknown error\n";
        }
        std::cout.flush();
        std::cerr.flush();
        std::_Exit(code);
      }
      running[pid] = next++;
    }
    int status = 0;
    const pid_t done = ::waitpid(-1, &status, WNOHANG);
    if (done > 0) {
      const auto it = running.find(done);
      if (it != running.end()) {
        codes[static_cast<std::size_t>(it->second)] =
            WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
        running.erase(it);
      }
      continue;
    }
    if (done < 0 && errno != EINTR && errno != ECHILD) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    if (installation::interrupt_requested()) {
      // what the runs finished is durable; the problems in progress are redone by --resume
      for (const auto& [child, unit] : running) ::kill(child, SIGTERM);
      for (const auto& [child, unit] : running) ::waitpid(child, &status, 0);
      throw installation::Interrupted{};
    }
    if (poll) poll();
    ::usleep(200000);
  }
  if (poll) poll();
  return codes;
}

}  // namespace octamp::experiments
