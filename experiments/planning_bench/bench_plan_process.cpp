// Whole-process benchmark of `octamp plan`: start to exit wall time and peak resident memory
// over repeated runs, as a user sees it. Target: median < 5 ms, peak RSS < 20 MB.
//   bench_plan_process OCTAMP_BINARY DOMAIN PROBLEM [RUNS]
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s OCTAMP_BINARY DOMAIN PROBLEM [RUNS]\n", argv[0]);
    return 2;
  }
  const int runs = argc > 4 ? std::atoi(argv[4]) : 200;
  std::vector<double> ms;
  long peak_kb = 0;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    if (pid == 0) {
      const int devnull = open("/dev/null", O_WRONLY);
      dup2(devnull, 1);
      execl(argv[1], argv[1], "plan", "--domain", argv[2], "--problem", argv[3], static_cast<char*>(nullptr));
      _exit(127);
    }
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      std::fprintf(stderr, "run %d: octamp plan failed (status %d)\n", i, status);
      return 1;
    }
    peak_kb = std::max(peak_kb, usage.ru_maxrss);
  }
  std::sort(ms.begin(), ms.end());
  std::printf("octamp plan process: runs=%d median=%.2f ms p10=%.2f ms p90=%.2f ms peak_rss=%.1f MB\n", runs,
              ms[ms.size() / 2], ms[ms.size() / 10], ms[ms.size() * 9 / 10], static_cast<double>(peak_kb) / 1024.0);
  return 0;
}
