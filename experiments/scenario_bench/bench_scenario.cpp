// Scene -> predicates benchmark. Targets on the 2-core machine: reading the predicates of a
// settled scene < 50 us (median); generating and settling a random scenario < 0.5 s.
#include <benchmark/benchmark.h>

#include <memory>

#include "core/installation/data_location.hpp"
#include "core/predicates/predicate_reader.hpp"
#include "core/statespace/initial_states.hpp"
#include "sim/scenario/scenario_realiser.hpp"
#include "sim/scenario/task_scene.hpp"

using namespace octamp;

namespace {

const sim::TaskScene& scene(const std::string& task) {
  static std::map<std::string, std::unique_ptr<sim::TaskScene>> scenes;
  auto& s = scenes[task];
  if (!s) s = std::make_unique<sim::TaskScene>(scenario::load_task_scenario(task, installation::data_dir()));
  return *s;
}

void BM_ReadFacts(benchmark::State& state, const std::string& task) {
  const auto& sc = scene(task);
  sim::World world(sc.model());
  const auto& states = sc.spec().initial_states;
  (void)sim::ScenarioRealiser(sc).realise(world, statespace::draw_state(states, 5), 5);
  std::size_t n = 0;
  for (auto _ : state) {
    const auto facts = sc.readFacts(world);
    n = facts.size();
    benchmark::DoNotOptimize(facts);
  }
  state.counters["facts"] = static_cast<double>(n);
  state.counters["contacts"] = static_cast<double>(world.raw()->ncon);
}

void BM_PredicatesOnly(benchmark::State& state, const std::string& task) {
  // the pure core part: the observation is already gathered
  const auto& sc = scene(task);
  sim::World world(sc.model());
  const auto& states = sc.spec().initial_states;
  (void)sim::ScenarioRealiser(sc).realise(world, statespace::draw_state(states, 5), 5);
  const auto obs = sc.observe(world);
  for (auto _ : state) {
    auto facts = predicates::read_facts(obs, sc.spec().vocabulary, sc.spec().tolerances);
    benchmark::DoNotOptimize(facts);
  }
}

void BM_Realise(benchmark::State& state, const std::string& task) {
  const auto& sc = scene(task);
  sim::World world(sc.model());
  const sim::ScenarioRealiser realiser(sc);
  const auto& states = sc.spec().initial_states;
  std::uint64_t seed = 0;
  int matched = 0, total = 0;
  for (auto _ : state) {
    const auto r = realiser.realise(world, statespace::draw_state(states, seed), seed);
    matched += r.matches();
    ++total;
    ++seed;
  }
  state.counters["match_rate"] = static_cast<double>(matched) / total;
}

void BM_LoadScene(benchmark::State& state, const std::string& task) {
  for (auto _ : state) {
    sim::TaskScene s(scenario::load_task_scenario(task, installation::data_dir()));
    benchmark::DoNotOptimize(s.model().raw());
  }
}

}  // namespace

BENCHMARK_CAPTURE(BM_ReadFacts, stacking, "stacking")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ReadFacts, pouring, "pouring")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_PredicatesOnly, stacking, "stacking")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_PredicatesOnly, pouring, "pouring")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Realise, stacking, "stacking")->Unit(benchmark::kMillisecond)->Iterations(30);
BENCHMARK_CAPTURE(BM_Realise, pouring, "pouring")->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK_CAPTURE(BM_LoadScene, stacking, "stacking")->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK_CAPTURE(BM_LoadScene, pouring, "pouring")->Unit(benchmark::kMillisecond)->Iterations(5);

BENCHMARK_MAIN();
