#include "core/installation/data_location.hpp"
#include "experiments/batch/figure_plotter.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <optional>

#include "experiments/batch/batch_folder.hpp"
#include <iostream>

namespace octamp::experiments {

namespace fs = std::filesystem;

namespace {

/// Runs a program with arguments (no shell: paths may hold anything); its exit code, -1 if it
/// could not start. `quiet` sends its output to /dev/null.
int run_program(const std::vector<std::string>& argv, bool quiet) {
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    if (quiet) {
      const int null = ::open("/dev/null", O_WRONLY);
      if (null >= 0) {
        ::dup2(null, 1);
        ::dup2(null, 2);
      }
    }
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    std::_Exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Runs the figure script with the first Python that can import matplotlib: $OCTAMP_PYTHON
/// alone when it is set, else Debian's own (python3-matplotlib is the documented dependency),
/// else python3 on the PATH (a pyenv or venv python3 first on the PATH may lack the module). The script itself is the probe (exit 3: no
/// matplotlib; 127: no such Python), so a Python starts once per figure, not twice; a Python
/// that fails otherwise is asked whether it has matplotlib before the script is blamed.
PlotResult run_script(const std::vector<std::string>& args) {
  const fs::path script = installation::data_dir() / "scripts" / "plot_figures.py";
  if (!fs::exists(script)) return {false, "no figures: " + script.string() + " is missing"};
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("OCTAMP_PYTHON"); env && *env) {
    candidates.emplace_back(env);
  } else {
    candidates.emplace_back("/usr/bin/python3");
    candidates.emplace_back("python3");
  }
  ::setenv("OCTAMP_PLOT_QUIET_WITHOUT_MATPLOTLIB", "1", 1);  // octamp says it below, once
  for (const auto& py : candidates) {
    std::vector<std::string> argv{py, script.string()};
    argv.insert(argv.end(), args.begin(), args.end());
    const int code = run_program(argv, false);
    if (code == 0) return {true, ""};
    // another failure is the script's only when this Python has matplotlib
    if (code != 3 && code != 127 && code != -1 && run_program({py, "-c", "import matplotlib"}, true) == 0)
      return {false, "no figures: " + script.string() + " exited with " + std::to_string(code)};
  }
  return {false, "no figures: no Python with matplotlib found (install Debian's python3-matplotlib, or point "
                 "OCTAMP_PYTHON at one); the CSV tables are complete, `octamp plot` draws them later"};
}

}  // namespace

PlotResult draw_curves(const fs::path& outdir, const std::vector<std::pair<std::string, fs::path>>& series) {
  std::vector<std::string> args{"curves", outdir.string()};
  for (const auto& [label, path] : series) args.push_back(label + "=" + path.string());
  PlotResult r = run_script(args);
  if (r.drawn) {
    for (const char* f : {"fig3_acs.png", "fig4_demo_ratio.png"})
      if (!fs::exists(outdir / f) || fs::file_size(outdir / f) == 0) return {false, "no figure: " + (outdir / f).string() + " was not written"};
  }
  return r;
}

PlotResult draw_planning(const fs::path& png, const fs::path& plans_csv) {
  PlotResult r = run_script({"planning", png.string(), plans_csv.string()});
  if (r.drawn && (!fs::exists(png) || fs::file_size(png) == 0)) return {false, "no figure: " + png.string() + " was not written"};
  return r;
}

PlotResult draw_disturbances(const fs::path& png, const fs::path& table_csv) {
  PlotResult r = run_script({"disturbances", png.string(), table_csv.string()});
  if (r.drawn && (!fs::exists(png) || fs::file_size(png) == 0)) return {false, "no figure: " + png.string() + " was not written"};
  return r;
}

void draw_batch_figures(const std::vector<BatchFolder>& batches, const fs::path& out) {
  std::vector<std::pair<std::string, fs::path>> series;
  for (const auto& b : batches) series.emplace_back(b.config.task + " (" + b.config.mode + ")", b.dir / "per_problem.csv");
  const PlotResult r = draw_curves(out, series);
  if (r.drawn) std::cout << "figures: " << (out / "fig3_acs.png").string() << ", " << (out / "fig4_demo_ratio.png").string() << "\n";
  else std::cout << r.message << "\n";
}

}  // namespace octamp::experiments
