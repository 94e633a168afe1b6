// Planner benchmark: parse, ground and search time for the hardest stacking and pouring
// problems (longest optimal plans over all enumerated initial states), a blocks-world series
// and LM-cut's ways of charging conditional effects on briefcase. Target: parse + ground +
// optimal search of the longest pouring problem < 1 ms.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>

#include "core/pddl/parser.hpp"
#include "core/planning/grounder.hpp"
#include "core/planning/planner.hpp"
#include "core/statespace/blocks_world.hpp"
#include "core/scenario/scenario_spec.hpp"
#include "core/statespace/initial_states.hpp"

using namespace octamp;

namespace {

const std::string kData = OCTAMP_SOURCE_DIR;  // a benchmark of this checkout: its scenarios and test data

struct Problem {
  std::string domain_text;
  std::string problem_text;
  std::size_t optimal_length = 0;
};

/// The initial state with the longest optimal plan of a task (ties: the first).
Problem hardest(const std::string& task) {
  Problem best;
  best.domain_text = pddl::read_text_file(kData + "/scenarios/" + task + "/domain.pddl");
  const auto spec = scenario::load_task_scenario(task, kData);
  const auto d = pddl::parse_domain(best.domain_text, task);
  for (const auto& s : spec.initial_states) {
    const std::string text = scenario::problem_text(spec, s.atoms, task);
    const auto o = planning::plan_problem(d, pddl::parse_problem(text, task, d), {});
    if (o.plan.size() > best.optimal_length) {
      best.optimal_length = o.plan.size();
      best.problem_text = text;
    }
  }
  return best;
}

const Problem& hardest_cached(const std::string& task) {
  static const Problem stacking = hardest("stacking");
  static const Problem pouring = hardest("pouring");
  return task == "stacking" ? stacking : pouring;
}

std::string blocks_domain() { return pddl::read_text_file(kData + "/tests/core/data/blocksworld-domain.pddl"); }

std::string reverse_tower(int n) { return statespace::reverse_tower_problem(n); }

void report(benchmark::State& state, const planning::PlanningOutcome& o) {
  state.counters["plan_length"] = static_cast<double>(o.plan.size());
  state.counters["expanded"] = static_cast<double>(o.stats.expanded);
  state.counters["actions"] = o.num_actions;
}

void BM_Whole(benchmark::State& state, const std::string& task, planning::SearchConfig config) {
  const Problem& p = hardest_cached(task);
  planning::PlanningOutcome o;
  for (auto _ : state) {
    o = planning::plan_texts(p.domain_text, "domain", p.problem_text, "problem", config);
    benchmark::DoNotOptimize(o);
  }
  report(state, o);
}

void BM_Parse(benchmark::State& state, const std::string& task) {
  const Problem& p = hardest_cached(task);
  for (auto _ : state) {
    const auto d = pddl::parse_domain(p.domain_text, "domain");
    auto pr = pddl::parse_problem(p.problem_text, "problem", d);
    benchmark::DoNotOptimize(pr);
  }
}

void BM_Ground(benchmark::State& state, const std::string& task) {
  const Problem& p = hardest_cached(task);
  const auto d = pddl::parse_domain(p.domain_text, "domain");
  const auto pr = pddl::parse_problem(p.problem_text, "problem", d);
  for (auto _ : state) {
    auto t = planning::ground(d, pr);
    benchmark::DoNotOptimize(t);
  }
}

void BM_Search(benchmark::State& state, const std::string& task, planning::SearchConfig config) {
  const Problem& p = hardest_cached(task);
  const auto d = pddl::parse_domain(p.domain_text, "domain");
  const auto t = planning::ground(d, pddl::parse_problem(p.problem_text, "problem", d));
  planning::SearchResult r;
  for (auto _ : state) {
    r = planning::search(t, config);
    benchmark::DoNotOptimize(r);
  }
  state.counters["plan_length"] = static_cast<double>(r.plan.size());
  state.counters["expanded"] = static_cast<double>(r.stats.expanded);
}

/// Times ground(d, p) and reports the task's size.
void timeGrounding(benchmark::State& state, const pddl::Domain& d, const pddl::Problem& p) {
  planning::GroundTask t;
  for (auto _ : state) {
    t = planning::ground(d, p);
    benchmark::DoNotOptimize(t);
  }
  state.counters["facts"] = t.num_facts();
  state.counters["actions"] = t.num_actions();
}

/// Grounding alone on a reversed tower of n blocks: the relaxed-reachability fixpoint needs
/// about n rounds there (each unstack frees the block below), which is what a naive fixpoint
/// pays for with n full enumerations.
void BM_GroundBlocksWorld(benchmark::State& state) {
  const auto d = pddl::parse_domain(blocks_domain(), "bw");
  const auto p = pddl::parse_problem(reverse_tower(static_cast<int>(state.range(0))), "rev", d);
  timeGrounding(state, d, p);
}

/// Grounding alone on gripper with n balls: two naive rounds, the first reaching most facts,
/// where a semi-naive continuation would cost more than the round that finds nothing.
void BM_GroundGripper(benchmark::State& state) {
  std::string objects = "rooma roomb left right", init = "(room rooma) (room roomb) (gripper left) (gripper right) "
                                                         "(at-robby rooma) (free left) (free right)";
  for (int i = 1; i <= state.range(0); ++i) {
    const std::string ball = "ball" + std::to_string(i);
    objects += " " + ball;
    init += " (ball " + ball + ") (at " + ball + " rooma)";
  }
  const auto d = pddl::parse_domain(pddl::read_text_file(kData + "/tests/core/data/gripper-domain.pddl"), "gripper");
  const auto p = pddl::parse_problem("(define (problem g) (:domain gripper) (:objects " + objects + ") (:init " + init +
                                         ") (:goal (at ball1 roomb)))",
                                     "g", d);
  timeGrounding(state, d, p);
}

void BM_BlocksWorld(benchmark::State& state, planning::SearchConfig config) {
  const std::string dom = blocks_domain();
  const std::string prob = reverse_tower(static_cast<int>(state.range(0)));
  planning::PlanningOutcome o;
  for (auto _ : state) {
    o = planning::plan_texts(dom, "bw", prob, "rev", config);
    benchmark::DoNotOptimize(o);
  }
  report(state, o);
}

/// Briefcase (the feature catalogue's conditional-effects domain: a move carries what is in
/// the case) with n locations and n portables, each to be carried from one random location
/// to another and the case back home. Fixed seed: the same task on every run.
std::string briefcase_problem(int n) {
  std::uint32_t seed = 1;
  auto next = [&] {
    seed = seed * 1103515245U + 12345U;
    return static_cast<int>((seed >> 16) & 0x7fffU);
  };
  std::string locations, portables, init = "(case-at l0)", goal;
  for (int i = 0; i < n; ++i) {
    locations += " l" + std::to_string(i);
    portables += " p" + std::to_string(i);
  }
  for (int i = 0; i < n; ++i) {
    const int from = next() % n;
    int to = next() % n;
    if (to == from) to = (from + 1) % n;
    init += " (at p" + std::to_string(i) + " l" + std::to_string(from) + ")";
    goal += " (at p" + std::to_string(i) + " l" + std::to_string(to) + ")";
  }
  return "(define (problem briefcase) (:domain briefcase) (:objects" + locations + " - location" + portables +
         " - portable) (:init " + init + ") (:goal (and " + goal + " (case-at l0))))";
}

/// A* with LM-cut on briefcase, charging conditional effects in the given way.
void BM_Briefcase(benchmark::State& state, planning::LmCutConditionalEffects charging) {
  const auto d = pddl::parse_domain(
      pddl::read_text_file(kData + "/tests/core/data/pddl_features/universal-effects/domain.pddl"), "briefcase");
  const auto t = planning::ground(d, pddl::parse_problem(briefcase_problem(static_cast<int>(state.range(0))), "b", d));
  const planning::SearchConfig config{planning::SearchAlgorithm::AStar, planning::HeuristicKind::LmCut, {}, charging};
  planning::SearchResult r;
  for (auto _ : state) {
    r = planning::search(t, config);
    benchmark::DoNotOptimize(r);
  }
  state.counters["cost"] = static_cast<double>(r.cost);
  state.counters["expanded"] = static_cast<double>(r.stats.expanded);
  state.counters["initial_h"] = r.stats.initial_h;
  state.counters["actions"] = t.num_actions();
}

const planning::SearchConfig kAStarLmCut{planning::SearchAlgorithm::AStar, planning::HeuristicKind::LmCut, {}};
const planning::SearchConfig kAStarHMax{planning::SearchAlgorithm::AStar, planning::HeuristicKind::HMax, {}};
const planning::SearchConfig kAStarBlind{planning::SearchAlgorithm::AStar, planning::HeuristicKind::Blind, {}};
const planning::SearchConfig kGbfsFF{planning::SearchAlgorithm::Gbfs, planning::HeuristicKind::FF, {}};

}  // namespace

BENCHMARK_CAPTURE(BM_Whole, pouring_astar_lmcut, "pouring", kAStarLmCut)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Whole, pouring_astar_hmax, "pouring", kAStarHMax)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Whole, pouring_astar_blind, "pouring", kAStarBlind)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Whole, pouring_gbfs_ff, "pouring", kGbfsFF)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Whole, stacking_astar_lmcut, "stacking", kAStarLmCut)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Whole, stacking_astar_hmax, "stacking", kAStarHMax)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Whole, stacking_gbfs_ff, "stacking", kGbfsFF)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Parse, pouring, "pouring")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Parse, stacking, "stacking")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Ground, pouring, "pouring")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Ground, stacking, "stacking")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Search, pouring_astar_lmcut, "pouring", kAStarLmCut)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Search, stacking_astar_lmcut, "stacking", kAStarLmCut)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Search, pouring_astar_hmax, "pouring", kAStarHMax)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Search, stacking_astar_hmax, "stacking", kAStarHMax)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GroundBlocksWorld)->Arg(10)->Arg(20)->Arg(40)->Arg(80)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GroundGripper)->Arg(60)->Arg(150)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BlocksWorld, astar_hmax, kAStarHMax)->DenseRange(4, 10, 2)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_BlocksWorld, astar_lmcut, kAStarLmCut)->DenseRange(4, 10, 2)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_BlocksWorld, gbfs_ff, kGbfsFF)->DenseRange(4, 10, 2)->Unit(benchmark::kMicrosecond);

BENCHMARK_CAPTURE(BM_Briefcase, best_of_both, planning::LmCutConditionalEffects::BestOfBoth)
    ->DenseRange(3, 5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Briefcase, context_splitting, planning::LmCutConditionalEffects::ContextSplitting)
    ->DenseRange(3, 5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Briefcase, per_action, planning::LmCutConditionalEffects::PerAction)
    ->DenseRange(3, 5)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
