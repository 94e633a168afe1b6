// A batch's speed against the physics it simulates:
//   bench_batch TASK [PROBLEMS] [BATCH_SEED]       (defaults: 10 problems, seed 1)
// runs the first PROBLEMS problems of run 0 of the batch (`octamp run --task TASK --seed
// BATCH_SEED`, the same problems and settings, in-process, one thread) and prints:
// - wall and CPU time, simulated time and control steps;
// - the time MuJoCo's own timers measured inside the steps of the executing world, and the
//   rest (the teacher's rehearsals on copies of the scene, the player's kinematic rehearsals,
//   IK, planning, learning, database, tables);
// - the physical limit: the cost of stepping the task's scene in MuJoCo alone (the scene as
//   the model file has it, at rest, the same model and timestep: what libmujoco-samples'
//   testspeed measures), and the batch's wall time per simulated second against it (target
//   <= 1.25);
// - grounding one action context in the loop: query + traversal + trajectory (the player's
//   kinematic rehearsals included), mean over the actions (target <= 2 ms in the pouring batch);
// - what a 10 x 50 batch on 2 processes comes to at this rate (an estimate: later problems
//   need fewer demonstrations than the first ones).

#include <sys/utsname.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <mujoco/mujoco.h>

#include "core/installation/data_location.hpp"
#include "experiments/execution_bench/bench_clocks.hpp"
#include "core/profiling/time_ledger.hpp"
#include "experiments/batch/batch_run.hpp"
#include "sim/world/world.hpp"

namespace {

using namespace octamp;
using bench::cpuNow;
using bench::mujocoSeconds;
using bench::wallNow;

std::string machine() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  while (std::getline(cpuinfo, line))
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  utsname u{};
  uname(&u);
  return model + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores, " + u.sysname + " " + u.release;
}

/// Seconds per control step of the scene stepped alone: a fresh World of the model at rest,
/// plain mj_step, the median of five rounds of `steps`.
double bareStepSeconds(const sim::Model& model, int steps) {
  std::vector<double> rounds;
  for (int r = 0; r < 5; ++r) {
    sim::World world(model);
    mjData* d = world.rawMutable();
    const double t0 = wallNow();
    for (int i = 0; i < steps; ++i) mj_step(model.raw(), d);
    rounds.push_back((wallNow() - t0) / steps);
  }
  std::sort(rounds.begin(), rounds.end());
  return rounds[rounds.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_batch TASK [PROBLEMS] [BATCH_SEED]\n");
    return 2;
  }
  experiments::BatchConfig config;
  config.task = argv[1];
  config.runs = 1;
  config.problems = argc > 2 ? std::max(1, std::atoi(argv[2])) : 10;
  config.seed = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1;
  const sim::TaskScene scene(scenario::load_task_scenario(config.task, OCTAMP_SOURCE_DIR));
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("octamp-bench-batch-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);

  mjcb_time = bench::microseconds;  // MuJoCo's timers measure its step functions in every data
  profiling::TimeLedger::enable(true);
  double physics = 0.0, simulated = 0.0, last_problem_physics = 0.0;
  std::vector<double> grounding, query, traversal, trajectory;
  int actions = 0, demonstrations = 0;
  experiments::BatchRun run(scene, config, 0, experiments::RunFolder{dir});
  (void)run.prepare();
  const double w0 = wallNow(), c0 = cpuNow();
  run.finish(
      [&](int, const execution::ProblemReport& report) {
        physics += last_problem_physics;
        last_problem_physics = 0.0;
        simulated += report.sim_seconds;
        demonstrations += report.demonstrations;
        for (const auto& a : report.actions) {
          ++actions;
          query.push_back(a.timings.query_ms);
          traversal.push_back(a.timings.traversal_ms);
          trajectory.push_back(a.timings.trajectory_ms);
          grounding.push_back(a.timings.query_ms + a.timings.traversal_ms + a.timings.trajectory_ms);
        }
      },
      [&](int) -> sim::StepObserver {
        // the executing world's timers accumulate over its problem: the last action has the total
        return [&](const sim::World& w, const execution::ActionRecord&) { last_problem_physics = mujocoSeconds(w.raw()); };
      });
  const double wall = wallNow() - w0, cpu = cpuNow() - c0;
  mjcb_time = nullptr;
  profiling::TimeLedger::enable(false);
  const std::vector<profiling::LedgerEntry> ledger = profiling::TimeLedger::entries();
  std::filesystem::remove_all(dir);

  const double dt = scene.model().timestep();
  const double steps = simulated / dt;
  const double bare = bareStepSeconds(scene.model(), 2000);
  const auto mean = [](const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / static_cast<double>(v.size());
  };
  std::printf("%s batch, run 0 of seed %llu, %d problems, in-process on one thread\n", config.task.c_str(),
              static_cast<unsigned long long>(config.seed), config.problems);
  std::printf("  machine: %s\n", machine().c_str());
  std::printf("  wall %.1f s, CPU %.1f s; simulated %.1f s = %.0f steps of %.0f ms; %d actions, %d demonstrated\n", wall,
              cpu, simulated, steps, 1e3 * dt, actions, demonstrations);
  std::printf("  MuJoCo inside the executing world's steps: %.1f s (%.0f %% of the wall), %.1f us per step\n", physics,
              100.0 * physics / wall, 1e6 * physics / steps);
  std::printf("  everything else (rehearsals on copies, kinematic rehearsals, IK, planning, learning, I/O): %.1f s\n",
              wall - physics);
  std::printf("  the scene stepped alone (at rest, mj_step): %.1f us per step = %.1f x real time\n", 1e6 * bare,
              dt / bare);
  std::printf("  wall per simulated second against that: %.2f x (target <= 1.25); against the executing world's own"
              " steps: %.2f x\n",
              wall / (steps * bare), wall / physics);
  std::printf("  grounding one AC, mean of %zu: query %.3f + traversal %.3f + trajectory %.3f = %.3f ms (target <= 2 ms)\n",
              grounding.size(), mean(query), mean(traversal), mean(trajectory), mean(grounding));
  std::printf("  where the wall time goes (octamp's scopes; each line its own time, nested ones apart):\n");
  double scoped = 0.0;
  for (const auto& e : ledger) {
    if (e.path.find('/') == std::string::npos) scoped += e.inclusive_seconds;
    std::printf("    %6.1f s %5.1f %%  %s (%ld)\n", e.exclusive_seconds, 100.0 * e.exclusive_seconds / wall, e.path.c_str(), e.count);
  }
  std::printf("    %6.1f s %5.1f %%  outside every scope (the batch's bookkeeping, the scene model's load)\n", wall - scoped,
              100.0 * (wall - scoped) / wall);
  std::printf("  at this rate a 10 x 50 batch on 2 processes: %.1f min (an estimate from the first %d problems)\n",
              wall / config.problems * 250.0 / 60.0, config.problems);
  return 0;
}
