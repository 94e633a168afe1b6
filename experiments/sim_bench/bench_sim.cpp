// Speed of the MuJoCo world with the controller in the loop, single-threaded: steps per second
// and real-time factor of each scene, at rest and during a scripted task.
//   bench_sim [repeats]
// Targets: stacking >= 100x real time, pouring with water >= 20x real time.

#include <CLI/CLI.hpp>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <numbers>

#include "sim/control/scripted.hpp"
#include "sim/world/error.hpp"
#include "sim/world/water.hpp"

namespace {

using namespace octamp::sim;

struct Measurement {
  long steps = 0;
  double simulated = 0.0;
  double wall = 0.0;
  double cpu = 0.0;  // this thread's CPU time: what the figures mean on a machine shared with others
  int peak_contacts = 0;  // largest ncon of any step, against the model's fixed nconmax
  int peak_rows = 0;      // largest nefc (constraint rows), against njmax
};

double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// runs `task` on a fresh world `repeats` times, timing only the stepping
Measurement measure(const Model& model, int repeats, const std::function<void(World&, Robot&)>& prepare,
                    const std::function<void(World&, Robot&)>& task) {
  Measurement m;
  for (int r = 0; r < repeats; ++r) {
    World world(model);
    Robot robot(model);
    setArmConfiguration(world, robot.arm().layout(), robot.arm().config().posture);
    prepare(world, robot);
    long steps = 0;
    robot.setObserver([&steps, &m](const World& w) {
      ++steps;
      m.peak_contacts = std::max(m.peak_contacts, w.raw()->ncon);
      m.peak_rows = std::max(m.peak_rows, w.raw()->nefc);
    });
    const double t0 = world.time();
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = threadCpuSeconds();
    task(world, robot);
    m.cpu += threadCpuSeconds() - cpu_start;
    m.wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    m.simulated += world.time() - t0;
    m.steps += steps;
  }
  return m;
}

void report(const char* scene, const Model& model, const char* workload, const Measurement& m, double target) {
  const double rtf = m.simulated / m.cpu;
  std::printf("%-9s %-36s %7.1f %8ld %10.0f %8.1f %10.0f %8.1f %5d/%-4d %5d/%-5d %s (>= %.0fx)\n", scene, workload,
              m.simulated, m.steps, static_cast<double>(m.steps) / m.cpu, rtf, static_cast<double>(m.steps) / m.wall,
              m.simulated / m.wall, m.peak_contacts, model.raw()->nconmax, m.peak_rows, model.raw()->njmax,
              rtf >= target ? "ok" : "BELOW TARGET", target);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Speed of the MuJoCo world with the controller in the loop: steps per second and real-time factor"};
  int repeats = 3;
  app.add_option("repeats", repeats, "repetitions of each workload (default 3)")->check(CLI::Range(1, 1000));
  CLI11_PARSE(app, argc, argv);
  try {
    const Model stacking = Model::scene("stacking");
    const Model pouring = Model::scene("pouring");
    std::printf("timestep %.1f ms; single thread; %d repeats each; real-time factors per CPU second of this thread (target) and per wall second\n", 1000.0 * stacking.timestep(), repeats);
    std::printf("%-9s %-36s %7s %8s %10s %8s %10s %8s %10s %11s\n", "scene", "workload", "sim s", "steps", "steps/cpu-s",
                "x real", "steps/wall-s", "x real", "peak con", "peak rows");
    const auto nothing = [](World&, Robot&) {};
    const auto hold = [](World& w, Robot& r) { r.wait(w, 10.0); };

    report("stacking", stacking, "hold posture 10 s", measure(stacking, repeats, nothing, hold), 100.0);
    report("stacking", stacking, "pick whiteB, stack on blueB", measure(stacking, repeats, nothing, [](World& w, Robot& r) {
             (void)pickFromTop(w, r, "whiteB");
             (void)placeFromTop(w, r, w.bodyPose("blueB").position + Eigen::Vector3d(0, 0, 0.0501));
           }), 100.0);

    report("pouring", pouring, "hold posture 10 s (30 beads)", measure(pouring, repeats, nothing, hold), 20.0);
    const auto clear_cups = [](World& w, Robot&) {
      w.setBodyPose("redC", {Eigen::Vector3d(0.46, -0.18, 0.7001), Eigen::Quaterniond::Identity()});
      w.setBodyPose("whiteC", {Eigen::Vector3d(0.55, 0.0, 0.7001), Eigen::Quaterniond::Identity()});
    };
    report("pouring", pouring, "pick bottle by side, pour into cup", measure(pouring, repeats, clear_cups, [](World& w, Robot& r) {
             (void)pickFromSide(w, r, "bottle", -std::numbers::pi / 3.0, 0.10);
             (void)pourInto(w, r, "whiteC");
           }), 20.0);
  } catch (const SimError& e) {
    std::fprintf(stderr, "bench_sim: %s\n", e.what());
    return 1;
  }
  return 0;
}
