// Success rates of the scripted pick-and-place trials over jittered starts (default 100 per
// trial), judged from the final physical poses. Single-threaded and deterministic:
//   pick_place_rates [starts] [first_seed]

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "sim/control/trials.hpp"
#include "sim/world/error.hpp"

int main(int argc, char** argv) {
  using namespace octamp::sim;
  CLI::App app{"Success rates of the scripted pick-and-place trials over jittered starts, judged from the final\n"
               "physical poses"};
  int starts = 100;
  std::uint64_t first = 1;
  app.add_option("starts", starts, "jittered starts per trial (default 100)")->check(CLI::Range(1, 1000000));
  app.add_option("first_seed", first, "seed of the first start (default 1)")->check(CLI::Range(std::uint64_t{0}, std::uint64_t{1} << 53));
  CLI11_PARSE(app, argc, argv);
  try {
    const Model stacking = Model::scene("stacking");
    const Model pouring = Model::scene("pouring");
    std::printf("%-36s %8s %8s %10s %10s\n", "trial", "success", "starts", "rate", "wall s");
    for (const TrialSpec& spec : standardTrials()) {
      const bool containers = spec.kind == TrialSpec::Kind::ContainerBySide || spec.kind == TrialSpec::Kind::Pour;
      const Model& model = containers ? pouring : stacking;
      int ok = 0;
      std::map<std::string, int> failures;
      const auto t0 = std::chrono::steady_clock::now();
      for (int i = 0; i < starts; ++i) {
        const TrialOutcome o = runTrial(model, spec, first + static_cast<std::uint64_t>(i));
        ok += o.success ? 1 : 0;
        if (!o.success) {
          ++failures[o.failure.substr(0, 60)];
          if (std::getenv("OCTAMP_VERBOSE") != nullptr) {
            std::printf("    seed %llu: %s\n", static_cast<unsigned long long>(first + static_cast<std::uint64_t>(i)),
                        o.failure.c_str());
          }
        }
      }
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("%-36s %8d %8d %9.1f%% %10.1f\n", spec.label().c_str(), ok, starts, 100.0 * ok / starts, wall);
      for (const auto& [why, n] : failures) std::printf("    %3d x %s\n", n, why.c_str());
      std::fflush(stdout);
    }
  } catch (const SimError& e) {
    std::fprintf(stderr, "pick_place_rates: %s\n", e.what());
    return 1;
  }
  return 0;
}
