// Speed of the execution loop, single-threaded, on the paper's Table II stacking problem:
//   bench_execution [repeats]
// - the whole problem with every action demonstrated (fresh database) and with every action
//   context known (teacher off), wall and CPU seconds, median of the repeats;
// - the loop's own work per control step against MuJoCo's: the CPU time of a replay minus the
//   time MuJoCo's own timers measured inside its step functions, per control step;
// - grounding one action context inside the loop: schema query, traversal ticks, trajectory
//   generation (paper: 5.7 / 10 / 10.6 ms).
// Targets: <= 1.5 s all known, <= 3 s all demonstrated, loop <= 10 % of mj_step,
// query + traversal + trajectory <= 2 ms per action context.


#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <mujoco/mujoco.h>

#include "core/scenario/scenario_spec.hpp"
#include "core/statespace/initial_states.hpp"
#include "experiments/execution_bench/bench_clocks.hpp"
#include "sim/execution/execution_loop.hpp"

namespace {

using namespace octamp;
using bench::cpuNow;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

std::uint64_t table2Seed() {
  const auto states = scenario::load_task_scenario("stacking", OCTAMP_SOURCE_DIR).initial_states;
  for (std::uint64_t s = 0;; ++s) {
    const auto& st = statespace::draw_state(states, s);
    if (st.contains("(under greenb tablem)") && st.contains("(under blueb greenb)") && st.contains("(under whiteb blueb)"))
      return s;
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const sim::TaskScene scene(scenario::load_task_scenario("stacking", OCTAMP_SOURCE_DIR));
  const std::uint64_t seed = table2Seed();
  schemadb::OpenOptions memory;
  memory.sync_to_disk = false;

  std::vector<double> demo_wall, demo_cpu;
  schemadb::SchemaDatabase learned(":memory:", memory);
  for (int r = 0; r < repeats; ++r) {
    schemadb::SchemaDatabase db(":memory:", memory);
    sim::TeachingOracle teacher(scene, seed);
    sim::ExecutionLoop loop(scene, r == 0 ? learned : db, &teacher);
    const double c0 = cpuNow();
    const auto report = loop.solve(seed);
    demo_cpu.push_back(cpuNow() - c0);
    demo_wall.push_back(report.wall_seconds);
    if (!report.solved) std::fprintf(stderr, "warning: the demonstrated run did not solve the problem\n");
  }

  mjcb_time = bench::microseconds;  // MuJoCo's own timers measure its step functions from here on
  std::vector<double> known_wall, known_cpu, physics_s, steps_n, query, traversal, trajectory, grounding;
  for (int r = 0; r < repeats; ++r) {
    sim::ExecutionLoop loop(scene, learned, nullptr);
    double physics = 0.0;
    const double c0 = cpuNow();
    const auto report = loop.solve(seed, {}, [&](const sim::World& w, const execution::ActionRecord&) {
      physics = bench::mujocoSeconds(w.raw());  // the timers accumulate over the run: the last action has the total
    });
    known_cpu.push_back(cpuNow() - c0);
    known_wall.push_back(report.wall_seconds);
    physics_s.push_back(physics);
    steps_n.push_back(report.sim_seconds / scene.model().timestep());
    for (const auto& a : report.actions) {
      query.push_back(a.timings.query_ms);
      traversal.push_back(a.timings.traversal_ms);
      trajectory.push_back(a.timings.trajectory_ms);
      grounding.push_back(a.timings.query_ms + a.timings.traversal_ms + a.timings.trajectory_ms);
    }
    if (!report.solved || report.demonstrations != 0)
      std::fprintf(stderr, "warning: the replay did not solve the problem from the database alone\n");
  }
  mjcb_time = nullptr;

  const double cpu = median(known_cpu), phys = median(physics_s), steps = median(steps_n);
  std::printf("Table II stacking problem (seed %llu), %d repeats, medians\n", static_cast<unsigned long long>(seed), repeats);
  std::printf("  every action demonstrated : wall %.3f s  cpu %.3f s   (target <= 3 s)\n", median(demo_wall), median(demo_cpu));
  std::printf("  every context known       : wall %.3f s  cpu %.3f s   (target <= 1.5 s)\n", median(known_wall), cpu);
  std::printf("  per control step (%.0f steps): MuJoCo %.1f us, everything else %.1f us = %.1f %% of MuJoCo's\n", steps,
              1e6 * phys / steps, 1e6 * (cpu - phys) / steps, 100.0 * (cpu - phys) / phys);
  std::printf("    (an upper bound: MuJoCo's timers leave out its integrator and part of collision sorting;\n"
              "     everything else = controller IK and impedance, gripper, schema ticks, trajectories,\n"
              "     contact monitor, predicates, planning, database; target <= 10 %% for the loop's own work.\n"
              "     valgrind --tool=callgrind splits instructions exactly: see docs/execution.md)\n");
  std::printf("  grounding one AC (%zu): query %.3f ms, traversal (all ticks) %.3f ms, trajectory %.3f ms, sum %.3f ms"
              " (target <= 2 ms; paper 5.7 / 10 / 10.6 ms)\n",
              query.size(), median(query), median(traversal), median(trajectory), median(grounding));
  return 0;
}
