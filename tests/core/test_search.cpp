// Search finds optimal plans with A*, valid plans with GBFS, and distinguishes proved
// unsolvable from limit reached.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <map>
#include <memory>
#include <queue>
#include <stdexcept>

#include "core/planning/grounder.hpp"
#include "core/planning/heuristics.hpp"
#include "core/planning/heuristics_testing.hpp"
#include "core/planning/planner.hpp"
#include "core/planning/search.hpp"
#include "core/planning/state_registry.hpp"
#include "core/planning/successor_generator.hpp"
#include "core/statespace/blocks_world.hpp"
#include "test_helpers.hpp"

using namespace octamp;
using planning::HeuristicKind;
using planning::SearchAlgorithm;
using planning::SearchConfig;
using planning::SearchStatus;

namespace {

planning::PlanningOutcome run(const std::string& dom, const std::string& prob, SearchConfig c) {
  const auto d = test::domain_file(dom);
  const auto p = test::problem_file(prob, d);
  auto o = planning::plan_problem(d, p, c);
  if (o.status == SearchStatus::Solved) {
    const auto v = planning::validate_plan(d, p, o.plan);
    EXPECT_TRUE(v.valid) << v.message;
  }
  return o;
}

std::string reverse_tower(int n) { return statespace::reverse_tower_problem(n); }

}  // namespace

TEST(Search, BlocksWorldOptimalLengthsAgreeAcrossAlgorithms) {
  const std::string dom = "tests/core/data/blocksworld-domain.pddl";
  const std::string prob = "tests/core/data/blocksworld-4.pddl";
  const auto bfs = run(dom, prob, {SearchAlgorithm::BreadthFirst, HeuristicKind::Blind, {}});
  ASSERT_EQ(bfs.status, SearchStatus::Solved);
  for (auto h : {HeuristicKind::LmCut, HeuristicKind::HMax, HeuristicKind::Blind}) {
    const auto a = run(dom, prob, {SearchAlgorithm::AStar, h, {}});
    ASSERT_EQ(a.status, SearchStatus::Solved) << to_string(h);
    EXPECT_EQ(a.plan.size(), bfs.plan.size()) << to_string(h);
  }
  const auto g = run(dom, prob, {SearchAlgorithm::Gbfs, HeuristicKind::FF, {}});
  ASSERT_EQ(g.status, SearchStatus::Solved);
  EXPECT_GE(g.plan.size(), bfs.plan.size());
}

TEST(Search, LmCutExpandsFewerNodesThanHmaxAndBlind) {
  const auto d = pddl::parse_domain(pddl::read_text_file(test::source_path("tests/core/data/blocksworld-domain.pddl")), "bw");
  const auto p = pddl::parse_problem(reverse_tower(6), "rev6", d);
  const auto lm = planning::plan_problem(d, p, {SearchAlgorithm::AStar, HeuristicKind::LmCut, {}});
  const auto hm = planning::plan_problem(d, p, {SearchAlgorithm::AStar, HeuristicKind::HMax, {}});
  const auto bl = planning::plan_problem(d, p, {SearchAlgorithm::AStar, HeuristicKind::Blind, {}});
  ASSERT_EQ(lm.status, SearchStatus::Solved);
  EXPECT_EQ(lm.plan.size(), 12U);  // b6 down to the table, then b5..b1 each lifted and stacked on it
  EXPECT_EQ(hm.plan.size(), lm.plan.size());
  EXPECT_EQ(bl.plan.size(), lm.plan.size());
  EXPECT_LT(lm.stats.expanded, hm.stats.expanded);
  EXPECT_LT(hm.stats.expanded, bl.stats.expanded);
  EXPECT_TRUE(planning::validate_plan(d, p, lm.plan).valid);
}

TEST(Search, GripperIsSolvedOptimally) {
  const auto o = run("tests/core/data/gripper-domain.pddl", "tests/core/data/gripper-4balls.pddl",
                     {SearchAlgorithm::AStar, HeuristicKind::LmCut, {}});
  ASSERT_EQ(o.status, SearchStatus::Solved);
  EXPECT_EQ(o.plan.size(), 11U);  // the known optimum for 4 balls
  const auto g = run("tests/core/data/gripper-domain.pddl", "tests/core/data/gripper-4balls.pddl",
                     {SearchAlgorithm::Gbfs, HeuristicKind::FF, {}});
  EXPECT_EQ(g.status, SearchStatus::Solved);
}

TEST(Search, ExhaustedSpaceIsProvedUnsolvable) {
  for (auto alg : {SearchAlgorithm::AStar, SearchAlgorithm::Gbfs, SearchAlgorithm::BreadthFirst}) {
    const auto o = run("tests/core/data/blocksworld-domain.pddl", "tests/core/data/blocksworld-unsolvable.pddl",
                       {alg, alg == SearchAlgorithm::Gbfs ? HeuristicKind::FF : HeuristicKind::LmCut, {}});
    EXPECT_EQ(o.status, SearchStatus::Unsolvable) << to_string(alg);
    EXPECT_TRUE(o.plan.empty());
  }
}

TEST(Search, RelaxedUnreachableGoalIsUnsolvableWithoutSearch) {
  const auto d = test::domain_file("scenarios/stacking/domain.pddl");
  const auto p = pddl::parse_problem(R"((define (problem x) (:domain stacking)
      (:objects whiteb - box tablel - tablepart)
      (:init (in hand air) (on tablel whiteb) (under whiteb tablel) (on whiteb air))
      (:goal (on tablel tablel))))",
                                     "x.pddl", d);
  const auto o = planning::plan_problem(d, p, {});
  EXPECT_EQ(o.status, SearchStatus::Unsolvable);
  EXPECT_EQ(o.stats.expanded, 0U);
}

TEST(Search, ExpansionLimitIsReportedAsLimitNotUnsolvable) {
  SearchConfig c{SearchAlgorithm::AStar, HeuristicKind::Blind, {}};
  c.limits.max_expansions = 3;
  const auto o = run("tests/core/data/blocksworld-domain.pddl", "tests/core/data/blocksworld-4.pddl", c);
  EXPECT_EQ(o.status, SearchStatus::LimitReached);
  EXPECT_EQ(o.limit_hit, "expansions");
  EXPECT_LE(o.stats.expanded, 3U);
}

TEST(Search, TimeLimitIsReported) {
  const auto d = pddl::parse_domain(pddl::read_text_file(test::source_path("tests/core/data/blocksworld-domain.pddl")), "bw");
  const auto p = pddl::parse_problem(reverse_tower(12), "rev12", d);
  SearchConfig c{SearchAlgorithm::BreadthFirst, HeuristicKind::Blind, {}};
  c.limits.max_seconds = 0.01;
  const auto o = planning::plan_problem(d, p, c);
  EXPECT_EQ(o.status, SearchStatus::LimitReached);
  EXPECT_EQ(o.limit_hit, "time");
}

TEST(Search, IsDeterministic) {
  const SearchConfig c{SearchAlgorithm::AStar, HeuristicKind::LmCut, {}};
  const auto a = run("scenarios/pouring/domain.pddl", "scenarios/pouring/problems/table2.pddl", c);
  const auto b = run("scenarios/pouring/domain.pddl", "scenarios/pouring/problems/table2.pddl", c);
  EXPECT_EQ(a.plan, b.plan);
  EXPECT_EQ(a.stats.expanded, b.stats.expanded);
}

TEST(Search, AForbiddenTransitionIsNeverTakenAndLeavesTheOptimumAmongTheRest) {
  const auto d = test::domain_file("tests/core/data/blocksworld-domain.pddl");
  const auto p = test::problem_file("tests/core/data/blocksworld-4.pddl", d);
  const planning::GroundTask task = planning::ground(d, p);
  const planning::StateLayout layout(task.num_facts());
  std::vector<std::uint64_t> init(static_cast<std::size_t>(layout.words()), 0);
  for (const int f : task.init) planning::StateLayout::set(init.data(), f);
  for (auto alg : {SearchAlgorithm::AStar, SearchAlgorithm::Gbfs, SearchAlgorithm::BreadthFirst}) {
    const SearchConfig c{alg, alg == SearchAlgorithm::Gbfs ? HeuristicKind::FF : HeuristicKind::HMax, {}};
    const auto free = planning::search(task, c);
    ASSERT_EQ(free.status, SearchStatus::Solved) << to_string(alg);
    // forbid every first step the free searches found, one after the other
    std::vector<planning::ForbiddenTransition> forbidden{{init, free.plan.front()}};
    const auto around = planning::search(task, c, forbidden);
    ASSERT_EQ(around.status, SearchStatus::Solved) << to_string(alg);
    EXPECT_NE(around.plan.front(), free.plan.front()) << to_string(alg);
    if (alg != SearchAlgorithm::Gbfs) {
      EXPECT_GE(around.plan.size(), free.plan.size()) << to_string(alg);
    }
    // the same action elsewhere stays allowed: forbidden only where one more fact holds than at
    // the start, it is not forbidden at the start
    std::vector<std::uint64_t> elsewhere = init;
    int extra = 0;
    while (planning::StateLayout::test(init.data(), extra)) ++extra;
    planning::StateLayout::set(elsewhere.data(), extra);
    const auto same = planning::search(task, c, {{elsewhere, free.plan.front()}});
    EXPECT_EQ(same.plan, free.plan) << to_string(alg);
  }
  // forbidding every applicable action at the root proves the task unsolvable that way
  const planning::SuccessorGenerator succ(task);
  std::vector<int> ops;
  succ.applicable(init.data(), ops);
  std::vector<planning::ForbiddenTransition> all;
  for (const int a : ops) all.push_back({init, a});
  EXPECT_EQ(planning::search(task, {SearchAlgorithm::AStar, HeuristicKind::HMax, {}}, all).status, SearchStatus::Unsolvable);
  EXPECT_THROW((void)planning::search(task, {}, {{init, static_cast<int>(task.actions.size())}}), std::invalid_argument);
  EXPECT_THROW((void)planning::search(task, {}, {{{}, 0}}), std::invalid_argument);
}

TEST(Heuristics, AdmissibleOnesNeverExceedTheOptimumAtTheRoot) {
  const auto d = test::domain_file("scenarios/pouring/domain.pddl");
  const auto p = test::problem_file("scenarios/pouring/problems/table2.pddl", d);
  const auto t = planning::ground(d, p);
  std::vector<std::uint64_t> s(static_cast<std::size_t>(planning::StateLayout(t.num_facts()).words()), 0);
  for (int f : t.init) planning::StateLayout::set(s.data(), f);
  const int hmax = planning::make_heuristic(HeuristicKind::HMax, t)->compute(s.data());
  const int lmcut = planning::make_heuristic(HeuristicKind::LmCut, t)->compute(s.data());
  const int ff = planning::make_heuristic(HeuristicKind::FF, t)->compute(s.data());
  EXPECT_GT(hmax, 0);
  EXPECT_GE(lmcut, hmax);  // LM-cut dominates h^max
  EXPECT_LE(lmcut, 9);     // the optimal plan has 9 steps
  EXPECT_GT(ff, 0);
}

TEST(Heuristics, FactsWantedFalseHaveComplementsInTheRelaxation) {
  // A goal of only negative literals and a negative precondition: dropping negative
  // conditions would give every relaxation heuristic 0 here (the quantum-layout IPC domain
  // has such a goal: LM-cut was 0 in every state and A* blind). With complement facts, h^max
  // sees the unlock before a switch-off and LM-cut finds all five landmarks.
  const std::string domain = R"((define (domain lights) (:requirements :strips :typing :negative-preconditions)
    (:types light) (:predicates (on ?l - light) (locked ?l - light))
    (:action unlock :parameters (?l - light) :precondition (locked ?l) :effect (not (locked ?l)))
    (:action switch-off :parameters (?l - light) :precondition (and (on ?l) (not (locked ?l)))
             :effect (not (on ?l)))))";
  const std::string problem = R"((define (problem three) (:domain lights) (:objects l1 l2 l3 - light)
    (:init (on l1) (on l2) (on l3) (locked l1) (locked l2))
    (:goal (and (not (on l1)) (not (on l2)) (not (on l3))))))";
  const auto d = pddl::parse_domain(domain, "lights.pddl");
  const auto p = pddl::parse_problem(problem, "three.pddl", d);
  const auto t = planning::ground(d, p);
  std::vector<std::uint64_t> s(static_cast<std::size_t>(planning::StateLayout(t.num_facts()).words()), 0);
  for (int f : t.init) planning::StateLayout::set(s.data(), f);
  EXPECT_EQ(planning::make_heuristic(HeuristicKind::HMax, t)->compute(s.data()), 2);
  EXPECT_EQ(planning::make_heuristic(HeuristicKind::LmCut, t)->compute(s.data()), 5);
  EXPECT_EQ(planning::make_heuristic(HeuristicKind::FF, t)->compute(s.data()), 5);
  // a state where the goal holds is 0 for all of them
  std::vector<std::uint64_t> done(s.size(), 0);
  for (auto kind : {HeuristicKind::HMax, HeuristicKind::LmCut, HeuristicKind::FF})
    EXPECT_EQ(planning::make_heuristic(kind, t)->compute(done.data()), 0) << planning::to_string(kind);
  for (auto kind : {HeuristicKind::HMax, HeuristicKind::LmCut}) {
    SearchConfig c;
    c.heuristic = kind;
    const auto o = planning::plan_problem(d, p, c);
    ASSERT_EQ(o.status, SearchStatus::Solved);
    EXPECT_EQ(o.plan.size(), 5U);
    EXPECT_TRUE(planning::validate_plan(d, p, o.plan).valid);
  }
}

// ---------------------------------------------------------------------------------------------
// Property tests: on random small tasks, A* with h^max and with LM-cut finds plans of the
// breadth-first length, and LM-cut never exceeds the optimal cost to go along an optimal plan.

namespace {

/// Deterministic generator (splitmix64), identical on every platform and standard library.
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
  /// Up to `max` distinct facts of `nf`, sorted (fewer when draws repeat).
  std::vector<int> subset(int max, int nf) {
    std::vector<int> v;
    const int c = below(max + 1);
    for (int i = 0; i < c; ++i) v.push_back(below(nf));
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return v;
  }
};

/// A random blocks-world configuration of blocks b1..bn as facts (towers over the table).
std::string random_towers(Rng& r, int n, bool with_clear) {
  std::vector<int> perm;
  for (int i = 1; i <= n; ++i) perm.push_back(i);
  for (int i = n - 1; i > 0; --i) std::swap(perm[static_cast<std::size_t>(i)], perm[static_cast<std::size_t>(r.below(i + 1))]);
  std::string out;
  int below = -1;
  for (int b : perm) {
    const std::string name = "b" + std::to_string(b);
    if (below < 0 || r.below(3) == 0) {
      if (below >= 0 && with_clear) out += " (clear b" + std::to_string(below) + ")";
      out += " (ontable " + name + ")";
    } else {
      out += " (on " + name + " b" + std::to_string(below) + ")";
    }
    below = b;
  }
  if (with_clear) out += " (clear b" + std::to_string(below) + ")";
  return out;
}

std::vector<std::uint64_t> packed(const planning::GroundTask& t, const std::vector<int>& facts) {
  std::vector<std::uint64_t> s(static_cast<std::size_t>(planning::StateLayout(t.num_facts()).words()), 0);
  for (int f : facts) planning::StateLayout::set(s.data(), f);
  return s;
}

/// Checks the properties on one grounded task; returns the BFS optimum (-1 when unsolvable).
int check_optimality_properties(const planning::GroundTask& t, const std::string& what) {
  const auto bfs = planning::search(t, {SearchAlgorithm::BreadthFirst, HeuristicKind::Blind, {}});
  EXPECT_NE(bfs.status, SearchStatus::LimitReached) << what;
  for (auto h : {HeuristicKind::HMax, HeuristicKind::LmCut, HeuristicKind::Blind}) {
    const auto a = planning::search(t, {SearchAlgorithm::AStar, h, {}});
    EXPECT_EQ(a.status, bfs.status) << what << " " << to_string(h);
    EXPECT_EQ(a.plan.size(), bfs.plan.size()) << what << " " << to_string(h);
    if (a.status == SearchStatus::Solved) {  // the plan really reaches the goal
      auto s = packed(t, t.init);
      for (int act : a.plan) {
        EXPECT_TRUE(planning::is_applicable(t.actions[static_cast<std::size_t>(act)], s.data())) << what;
        planning::apply(t.actions[static_cast<std::size_t>(act)], s.data());
      }
      EXPECT_TRUE(planning::is_goal(t, s.data())) << what << " " << to_string(h);
    }
  }
  const auto g = planning::search(t, {SearchAlgorithm::Gbfs, HeuristicKind::FF, {}});
  EXPECT_EQ(g.status, bfs.status) << what;
  if (bfs.status != SearchStatus::Solved) return -1;
  // Along the optimal plan, h(s_i) <= |plan| - i for both admissible heuristics, and LM-cut
  // dominates h^max.
  auto lmcut = planning::make_heuristic(HeuristicKind::LmCut, t);
  auto hmax = planning::make_heuristic(HeuristicKind::HMax, t);
  auto s = packed(t, t.init);
  const int n = static_cast<int>(bfs.plan.size());
  for (int i = 0; i <= n; ++i) {
    const int lm = lmcut->compute(s.data());
    const int hm = hmax->compute(s.data());
    EXPECT_LE(lm, n - i) << what << " at step " << i;
    EXPECT_LE(hm, n - i) << what << " at step " << i;
    EXPECT_GE(lm, hm) << what << " at step " << i;
    if (i < n) planning::apply(t.actions[static_cast<std::size_t>(bfs.plan[static_cast<std::size_t>(i)])], s.data());
  }
  return n;
}

}  // namespace

TEST(SearchProperties, RandomBlocksWorldAStarMatchesBreadthFirst) {
  const auto d = test::domain_file("tests/core/data/blocksworld-domain.pddl");
  Rng r{20261212};
  for (int k = 0; k < 40; ++k) {
    const int n = 3 + k % 3;  // 3..5 blocks
    std::string objs;
    for (int i = 1; i <= n; ++i) objs += " b" + std::to_string(i);
    const std::string init = random_towers(r, n, true);
    std::string goal = random_towers(r, n, false);
    const std::string text = "(define (problem p) (:domain blocksworld) (:objects" + objs + " - block) (:init (handempty)" +
                             init + ") (:goal (and" + goal + ")))";
    const auto p = pddl::parse_problem(text, "random-bw", d);
    const auto t = planning::ground(d, p);
    EXPECT_GE(check_optimality_properties(t, text), 0) << text;  // blocks world is always solvable
  }
}

TEST(SearchProperties, RandomGripperAStarMatchesBreadthFirst) {
  const auto d = test::domain_file("tests/core/data/gripper-domain.pddl");
  Rng r{7};
  for (int k = 0; k < 20; ++k) {
    const int rooms = 2 + k % 2, balls = 1 + k % 3;
    std::string objs = " left right", init = " (gripper left) (gripper right) (free left) (free right)", goal;
    for (int i = 0; i < rooms; ++i) {
      objs += " room" + std::to_string(i);
      init += " (room room" + std::to_string(i) + ")";
    }
    init += " (at-robby room" + std::to_string(r.below(rooms)) + ")";
    for (int i = 0; i < balls; ++i) {
      const std::string b = "ball" + std::to_string(i);
      objs += " " + b;
      init += " (ball " + b + ") (at " + b + " room" + std::to_string(r.below(rooms)) + ")";
      goal += " (at " + b + " room" + std::to_string(r.below(rooms)) + ")";
    }
    const std::string text = "(define (problem p) (:domain gripper) (:objects" + objs + ") (:init" + init +
                             ") (:goal (and" + goal + ")))";
    const auto p = pddl::parse_problem(text, "random-gripper", d);
    EXPECT_GE(check_optimality_properties(planning::ground(d, p), text), 0) << text;
  }
}

TEST(SearchProperties, RandomGroundStripsTasksAStarMatchesBreadthFirst) {
  // Unstructured tasks: multi-effect actions, empty preconditions, negative preconditions,
  // actions that add what they delete; many are unsolvable.
  Rng r{42};
  int solved = 0;
  for (int k = 0; k < 1500; ++k) {
    planning::GroundTask t;
    const int nf = 5 + r.below(12);
    for (int f = 0; f < nf; ++f) t.facts.push_back("(f" + std::to_string(f) + ")");
    auto some = [&](int max) { return r.subset(max, nf); };
    const int na = 4 + r.below(30);
    for (int a = 0; a < na; ++a) {
      planning::GroundAction g;
      // a std::string first: GCC 12 at -O3 warns falsely (-Wstringop-overflow) on "a" + ... here
      g.name = std::string("a") + std::to_string(a);
      g.pre = some(3);
      if (r.below(4) == 0) {
        for (int f : some(1))
          if (!std::binary_search(g.pre.begin(), g.pre.end(), f)) g.pre_neg.push_back(f);
      }
      g.add = some(3);
      if (g.add.empty()) g.add.push_back(r.below(nf));
      std::vector<int> del = some(3), del_only;
      std::set_difference(del.begin(), del.end(), g.add.begin(), g.add.end(), std::back_inserter(del_only));
      g.del = del_only;
      t.actions.push_back(std::move(g));
    }
    t.init = some(3);
    t.goal_pos = some(3);
    for (int f : some(1))
      if (!std::binary_search(t.goal_pos.begin(), t.goal_pos.end(), f)) t.goal_neg.push_back(f);
    if (check_optimality_properties(t, "random task " + std::to_string(k)) > 0) ++solved;
  }
  EXPECT_GT(solved, 150);  // the generator must produce enough solvable tasks to mean something
}

TEST(Search, TimeLimitIsCheckedOnEveryExpansionOfTasksWithCostlyExpansions) {
  // 60 blocks: ~3600 ground actions, 0.3-1 ms per A*/h^max expansion. The clock used
  // to be read only when the expansion count was a multiple of 256, so a 5 ms limit ended the
  // search after 256 expansions (0.06-0.25 s). What is checked is that behaviour, not the wall
  // time (unit tests assert no timings; performance is for the benchmarks): the search stops
  // on the first expansion after the limit, so it cannot have reached the 256th (with the old
  // check it stops at exactly 256). On the project machine about 16 expansions fit in 5 ms; a
  // loaded machine only makes them slower, hence fewer, and only one 16x faster could fit 256.
  const auto d = pddl::parse_domain(pddl::read_text_file(test::source_path("tests/core/data/blocksworld-domain.pddl")), "bw");
  const auto p = pddl::parse_problem(reverse_tower(60), "rev60", d);
  const auto t = planning::ground(d, p);
  SearchConfig c{SearchAlgorithm::AStar, HeuristicKind::HMax, {}};
  c.limits.max_seconds = 0.005;
  const auto r = planning::search(t, c);
  EXPECT_EQ(r.status, SearchStatus::LimitReached);
  EXPECT_EQ(r.limit_hit, "time");
  EXPECT_TRUE(r.plan.empty());
  EXPECT_GE(r.seconds, c.limits.max_seconds);  // it stopped because the limit had passed, not before
  RecordProperty("expanded", static_cast<int>(r.stats.expanded));
  EXPECT_LT(r.stats.expanded, 256U) << "the time limit is not checked on every expansion";
}

// ---------------------------------------------------------------------------------------------
// Costs and conditional effects: on random ground tasks with action costs 0..4 and conditional
// effects, A* with h^max, LM-cut and blind finds plans of the optimal cost that a uniform-cost
// search written here finds (its own successor function: conditions read from the old state,
// deletes before adds), and both admissible heuristics stay below the optimal cost to go.

namespace {

using Bits = std::vector<bool>;

bool holds_all(const Bits& s, const std::vector<int>& pos, const std::vector<int>& neg) {
  return std::all_of(pos.begin(), pos.end(), [&](int f) { return s[static_cast<std::size_t>(f)]; }) &&
         std::none_of(neg.begin(), neg.end(), [&](int f) { return s[static_cast<std::size_t>(f)]; });
}

Bits reference_successor(const planning::GroundAction& a, const Bits& s) {
  Bits next = s;
  std::vector<int> adds = a.add, dels = a.del;
  for (const auto& e : a.conditional) {
    if (!holds_all(s, e.pre, e.pre_neg)) continue;
    adds.insert(adds.end(), e.add.begin(), e.add.end());
    dels.insert(dels.end(), e.del.begin(), e.del.end());
  }
  for (int f : dels) next[static_cast<std::size_t>(f)] = false;
  for (int f : adds) next[static_cast<std::size_t>(f)] = true;
  return next;
}

/// Dijkstra over states as bit vectors: the optimal cost from `s` (-1 when none).
std::int64_t reference_cost_to_go(const planning::GroundTask& t, const Bits& start) {
  std::map<Bits, std::int64_t> best{{start, 0}};
  using Entry = std::pair<std::int64_t, Bits>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  open.emplace(0, start);
  while (!open.empty()) {
    auto [g, s] = open.top();
    open.pop();
    if (g > best.at(s)) continue;
    if (holds_all(s, t.goal_pos, t.goal_neg)) return g;
    for (const auto& a : t.actions) {
      if (!holds_all(s, a.pre, a.pre_neg)) continue;
      Bits next = reference_successor(a, s);
      const std::int64_t c = g + a.cost;
      const auto it = best.find(next);
      if (it != best.end() && it->second <= c) continue;
      best[next] = c;
      open.emplace(c, std::move(next));
    }
  }
  return -1;
}

/// A random ground task: 4..11 facts, 3..16 actions costing 0..4 (times 700 with
/// `large_costs`), negative preconditions, up to `max_effects` conditional effects per action.
planning::GroundTask random_cost_task(Rng& r, bool large_costs, int max_effects = 2) {
  planning::GroundTask t;
  const int nf = 4 + r.below(8);
  for (int f = 0; f < nf; ++f) t.facts.push_back("(f" + std::to_string(f) + ")");
  auto some = [&](int max) { return r.subset(max, nf); };
  auto minus = [](std::vector<int> a, const std::vector<int>& b) {
    std::vector<int> out;
    std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
    return out;
  };
  const int na = 3 + r.below(14);
  for (int a = 0; a < na; ++a) {
    planning::GroundAction g;
    g.name = "a" + std::to_string(a);
    g.cost = r.below(5) * (large_costs ? 700 : 1);  // zero-cost actions included
    g.pre = some(2);
    if (r.below(3) == 0) g.pre_neg = minus(some(1), g.pre);
    g.add = some(2);
    g.del = minus(some(2), g.add);
    const int ne = r.below(max_effects + 1);
    for (int e = 0; e < ne; ++e) {
      planning::ConditionalEffect ce;
      ce.pre = some(2);
      if (r.below(2) == 0) ce.pre_neg = minus(some(1), ce.pre);
      ce.add = some(2);
      ce.del = minus(some(1), ce.add);
      if (ce.add.empty() && ce.del.empty()) ce.add.push_back(r.below(nf));
      g.conditional.push_back(std::move(ce));
    }
    t.actions.push_back(std::move(g));
  }
  t.init = some(3);
  t.goal_pos = some(3);
  t.goal_neg = minus(some(1), t.goal_pos);
  return t;
}

}  // namespace

TEST(SearchProperties, RandomTasksWithCostsAndConditionalEffectsAreSolvedCostOptimally) {
  Rng r{2026};
  int solved = 0, with_effects_used = 0;
  for (int k = 0; k < 800; ++k) {
    // zero-cost actions included; every fourth task costs up to 2800 per action, which the
    // relaxation explores with a binary heap instead of buckets
    planning::GroundTask t = random_cost_task(r, k % 4 == 0);
    const int nf = t.num_facts();
    const std::string what = "random cost task " + std::to_string(k);
    Bits init(static_cast<std::size_t>(nf), false);
    for (int f : t.init) init[static_cast<std::size_t>(f)] = true;
    const std::int64_t optimum = reference_cost_to_go(t, init);
    const auto configs = test::optimal_search_configs();
    for (const auto& [h, config] : configs) {
      const auto a = planning::search(t, config);
      ASSERT_EQ(a.status == SearchStatus::Solved, optimum >= 0) << what << " " << h;
      if (optimum < 0) continue;
      EXPECT_EQ(a.cost, optimum) << what << " " << h;
      Bits s = init;
      std::int64_t cost = 0;
      for (int act : a.plan) {
        const auto& ga = t.actions[static_cast<std::size_t>(act)];
        ASSERT_TRUE(holds_all(s, ga.pre, ga.pre_neg)) << what;
        if (std::any_of(ga.conditional.begin(), ga.conditional.end(),
                        [&](const planning::ConditionalEffect& e) { return holds_all(s, e.pre, e.pre_neg); }))
          ++with_effects_used;
        s = reference_successor(ga, s);
        cost += ga.cost;
      }
      EXPECT_TRUE(holds_all(s, t.goal_pos, t.goal_neg)) << what << " " << h;
      EXPECT_EQ(cost, a.cost) << what;
    }
    if (optimum < 0) continue;
    ++solved;
    // admissibility along the states of an optimal plan
    const auto plan = planning::search(t, {SearchAlgorithm::AStar, HeuristicKind::Blind, {}}).plan;
    auto lmcut = planning::make_heuristic(HeuristicKind::LmCut, t);
    auto hmax = planning::make_heuristic(HeuristicKind::HMax, t);
    Bits s = init;
    for (std::size_t i = 0; i <= plan.size(); ++i) {
      const auto packed_s = [&] {
        std::vector<int> facts;
        for (int f = 0; f < nf; ++f)
          if (s[static_cast<std::size_t>(f)]) facts.push_back(f);
        return packed(t, facts);
      }();
      const std::int64_t to_go = reference_cost_to_go(t, s);
      const int lm = lmcut->compute(packed_s.data());
      const int hm = hmax->compute(packed_s.data());
      EXPECT_LE(lm, to_go) << what << " at step " << i;
      EXPECT_LE(hm, to_go) << what << " at step " << i;
      EXPECT_GE(lm, hm) << what << " at step " << i;
      if (i < plan.size()) s = reference_successor(t.actions[static_cast<std::size_t>(plan[i])], s);
    }
  }
  EXPECT_GT(solved, 200);            // enough solvable tasks to mean something
  EXPECT_GT(with_effects_used, 100);  // and plans that rely on conditional effects firing
}

// ---------------------------------------------------------------------------------------------
// LM-cut with conditional effects. On every reachable state of small tasks with
// conditional effects, context splitting alone stays at or below the optimal cost to go,
// which a backward Dijkstra over the explicit state graph gives (with the reference successor
// function above), and at or above h^max without taking a max; BestOfBoth, the larger of
// context splitting and per-action charging, stays below the optimum too.

namespace {

/// The states reachable from the initial one, each with its optimal cost to go (-1: none).
struct ExplicitSpace {
  std::vector<Bits> states;
  std::vector<std::int64_t> to_go;
};

ExplicitSpace explore(const planning::GroundTask& t) {
  ExplicitSpace space;
  std::map<Bits, int> index;
  std::vector<std::vector<std::pair<int, int>>> into;  // state -> (predecessor, action cost)
  Bits init(static_cast<std::size_t>(t.num_facts()), false);
  for (int f : t.init) init[static_cast<std::size_t>(f)] = true;
  index.emplace(init, 0);
  space.states.push_back(init);
  into.emplace_back();
  for (std::size_t i = 0; i < space.states.size(); ++i) {
    for (const auto& a : t.actions) {
      if (!holds_all(space.states[i], a.pre, a.pre_neg)) continue;
      Bits next = reference_successor(a, space.states[i]);
      const auto [it, fresh] = index.emplace(next, static_cast<int>(space.states.size()));
      if (fresh) {
        space.states.push_back(std::move(next));
        into.emplace_back();
      }
      into[static_cast<std::size_t>(it->second)].emplace_back(static_cast<int>(i), a.cost);
    }
  }
  space.to_go.assign(space.states.size(), -1);
  using Entry = std::pair<std::int64_t, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  for (std::size_t i = 0; i < space.states.size(); ++i)
    if (holds_all(space.states[i], t.goal_pos, t.goal_neg)) {
      space.to_go[i] = 0;
      open.emplace(0, static_cast<int>(i));
    }
  while (!open.empty()) {
    const auto [g, i] = open.top();
    open.pop();
    if (g > space.to_go[static_cast<std::size_t>(i)]) continue;
    for (const auto& [from, cost] : into[static_cast<std::size_t>(i)]) {
      auto& best = space.to_go[static_cast<std::size_t>(from)];
      if (best >= 0 && best <= g + cost) continue;
      best = g + cost;
      open.emplace(best, from);
    }
  }
  return space;
}

struct SplittingCounts {
  int states = 0;
  int above_per_action = 0;  // BestOfBoth strictly above per-action charging
  int split_below_per_action = 0;  // context splitting alone below it (why BestOfBoth takes both)
  int above_hmax = 0;
  void add(const SplittingCounts& n) {
    states += n.states;
    above_per_action += n.above_per_action;
    split_below_per_action += n.split_below_per_action;
    above_hmax += n.above_hmax;
  }
};

/// Checks the LM-cut variants against the optimum and h^max on every reachable state of `t`.
SplittingCounts check_context_splitting(const planning::GroundTask& t, const std::string& what) {
  using planning::LmCutConditionalEffects;
  constexpr int kInf = planning::Heuristic::kInfinity;
  const ExplicitSpace space = explore(t);
  auto both = planning::make_heuristic(HeuristicKind::LmCut, t, LmCutConditionalEffects::BestOfBoth);
  auto split = planning::make_heuristic(HeuristicKind::LmCut, t, LmCutConditionalEffects::ContextSplitting);
  auto per_action = planning::make_heuristic(HeuristicKind::LmCut, t, LmCutConditionalEffects::PerAction);
  auto hmax = planning::make_heuristic(HeuristicKind::HMax, t);
  SplittingCounts n;
  for (std::size_t i = 0; i < space.states.size(); ++i) {
    std::vector<int> facts;
    for (int f = 0; f < t.num_facts(); ++f)
      if (space.states[i][static_cast<std::size_t>(f)]) facts.push_back(f);
    const auto s = packed(t, facts);
    const int hb = both->compute(s.data()), hs = split->compute(s.data());
    const int hp = per_action->compute(s.data()), hm = hmax->compute(s.data());
    const std::int64_t to_go = space.to_go[i];
    const std::string where = what + ", state " + std::to_string(i) + " (to go " + std::to_string(to_go) + ")";
    EXPECT_GE(hs, hm) << where;
    EXPECT_GE(hp, hm) << where;  // the default, with its max
    EXPECT_GE(hb, hs) << where;
    EXPECT_GE(hb, hp) << where;
    // relaxed reachability alone decides the dead ends they prove
    EXPECT_EQ(hs == kInf, hm == kInf) << where;
    EXPECT_EQ(hb == kInf, hm == kInf) << where;
    if (to_go >= 0) {
      EXPECT_LE(hs, to_go) << where;
      EXPECT_LE(hb, to_go) << where;
      EXPECT_LE(hp, to_go) << where;
    }
    ++n.states;
    n.above_per_action += hb > hp;
    n.split_below_per_action += hs < hp;
    n.above_hmax += hb > hm;
  }
  return n;
}

}  // namespace

TEST(SearchProperties, LmCutWithConditionalEffectsIsBetweenHmaxAndTheOptimumOnEveryState) {
  Rng r{13};
  SplittingCounts random, catalogue;
  for (int k = 0; k < 500; ++k)  // more conditional effects per action than above: more cuts with several
    random.add(check_context_splitting(random_cost_task(r, k % 5 == 0, 4), "random cost task " + std::to_string(k)));
  // the feature catalogue's tasks with conditional effects, and a larger briefcase
  for (const std::string feature : {"conditional-effects", "universal-effects"}) {
    const auto d = test::domain_file("tests/core/data/pddl_features/" + feature + "/domain.pddl");
    const auto t = planning::ground(d, test::problem_file("tests/core/data/pddl_features/" + feature + "/problem.pddl", d));
    ASSERT_TRUE(t.axioms.empty());  // the reference successor has no axioms
    catalogue.add(check_context_splitting(t, feature));
  }
  const auto d = test::domain_file("tests/core/data/pddl_features/universal-effects/domain.pddl");
  const auto p = pddl::parse_problem(
      "(define (problem briefcase-3) (:domain briefcase) (:objects home office shop - location p1 p2 p3 - portable)"
      " (:init (case-at home) (at p1 home) (at p2 office) (at p3 shop))"
      " (:goal (and (at p1 office) (at p2 shop) (at p3 home) (case-at home))))",
      "briefcase-3", d);
  const auto briefcase = check_context_splitting(planning::ground(d, p), "briefcase-3");
  for (const auto& [name, n] : {std::pair{"random", random}, {"catalogue", catalogue}, {"briefcase", briefcase}}) {
    const std::string prefix = name;
    RecordProperty(prefix + "_states", n.states);
    RecordProperty(prefix + "_above_per_action", n.above_per_action);
    RecordProperty(prefix + "_split_below_per_action", n.split_below_per_action);
    RecordProperty(prefix + "_above_hmax", n.above_hmax);
  }
  EXPECT_GT(random.states, 20000);
  // the bounds mean something only where context splitting changes values
  EXPECT_GT(random.above_per_action, 100);
  EXPECT_GT(briefcase.above_per_action, 10);
}

TEST(SearchProperties, ContextSplittingPastItsCopyCapStaysAdmissibleAndAboveHmax) {
  // The cap on copies per evaluation is far above what these tasks need, so it is lowered
  // here: with no copies allowed no piece is ever split and the value is PerAction's; with a
  // few, splits stop part way through an evaluation and the rest is charged per action.
  using planning::LmCutConditionalEffects;
  EXPECT_THROW((void)planning::detail::make_lmcut(planning::GroundTask{}, LmCutConditionalEffects::ContextSplitting, -1),
               std::invalid_argument);
  Rng r{31};
  int capped_below_uncapped = 0;
  for (int k = 0; k < 200; ++k) {
    const auto t = random_cost_task(r, false, 4);
    const ExplicitSpace space = explore(t);
    auto per_action = planning::make_heuristic(HeuristicKind::LmCut, t, LmCutConditionalEffects::PerAction);
    auto uncapped = planning::make_heuristic(HeuristicKind::LmCut, t, LmCutConditionalEffects::ContextSplitting);
    auto hmax = planning::make_heuristic(HeuristicKind::HMax, t);
    std::vector<std::unique_ptr<planning::Heuristic>> capped, capped_both;
    for (int cap : {0, 1, 4}) {
      capped.push_back(planning::detail::make_lmcut(t, LmCutConditionalEffects::ContextSplitting, cap));
      capped_both.push_back(planning::detail::make_lmcut(t, LmCutConditionalEffects::BestOfBoth, cap));
    }
    for (std::size_t i = 0; i < space.states.size(); ++i) {
      std::vector<int> facts;
      for (int f = 0; f < t.num_facts(); ++f)
        if (space.states[i][static_cast<std::size_t>(f)]) facts.push_back(f);
      const auto s = packed(t, facts);
      const std::string where = "random cost task " + std::to_string(k) + ", state " + std::to_string(i);
      const int hm = hmax->compute(s.data()), full = uncapped->compute(s.data());
      const int hp = per_action->compute(s.data());
      EXPECT_EQ(capped[0]->compute(s.data()), hp) << where;
      // the best of both stays the larger of the two, h^max included, however the cap falls
      for (std::size_t c = 0; c < capped_both.size(); ++c) {
        const int hb = capped_both[c]->compute(s.data());
        EXPECT_GE(hb, hp) << where << ", best of both, cap " << c;
        EXPECT_GE(hb, hm) << where << ", best of both, cap " << c;
        if (space.to_go[i] >= 0) {
          EXPECT_LE(hb, space.to_go[i]) << where << ", best of both, cap " << c;
        }
      }
      for (std::size_t c = 1; c < capped.size(); ++c) {
        const int h = capped[c]->compute(s.data());
        EXPECT_GE(h, hm) << where << ", cap " << c;
        if (space.to_go[i] >= 0) {
          EXPECT_LE(h, space.to_go[i]) << where << ", cap " << c;
        }
        capped_below_uncapped += h < full;
      }
    }
  }
  EXPECT_GT(capped_below_uncapped, 0);  // the caps did stop splits that mattered
}

TEST(Heuristics, ContextSplittingChargesAnActionOnlyWhereItsCutEffectFires) {
  // Two copies of one gadget, i = 1, 2: a_i (cost 1) adds x_i, and where y_i holds also g_i;
  // b_i (cost 1) needs x_i and adds y_i; the goal is g_1 and g_2, from nothing. Each a_i must
  // be applied twice, before b_i (for x_i) and after it (for g_i), in the relaxation too: h*
  // = h+ = 6. h^max = 3 (x_i 1, y_i 2, g_i 3).
  // In each gadget LM-cut's first cut is {a_i's effect g_i} (cost 1). Charged per action, it
  // makes a_i's x_i free as well, so the next cut, {b_i}, is the last: 2 per gadget, 4 in all.
  // With context splitting only a_i applied where y_i holds pays; a_i elsewhere keeps cost 1
  // for x_i, and after {b_i} a third cut {a_i adding x_i} costs 1 more: 3 per gadget, 6.
  planning::GroundTask t;
  t.facts = {"(x1)", "(y1)", "(g1)", "(x2)", "(y2)", "(g2)"};
  for (int i = 0; i < 2; ++i) {
    const int x = 3 * i, y = 3 * i + 1, g = 3 * i + 2;
    planning::GroundAction a;
    a.name = "a" + std::to_string(i + 1);
    a.add = {x};
    a.conditional.push_back({{y}, {}, {g}, {}});
    planning::GroundAction b;
    b.name = "b" + std::to_string(i + 1);
    b.pre = {x};
    b.add = {y};
    t.actions.push_back(a);
    t.actions.push_back(b);
    t.goal_pos.push_back(g);
  }
  using planning::LmCutConditionalEffects;
  const auto s = packed(t, t.init);
  auto h = [&](LmCutConditionalEffects mode) { return planning::make_heuristic(HeuristicKind::LmCut, t, mode)->compute(s.data()); };
  EXPECT_EQ(planning::make_heuristic(HeuristicKind::HMax, t)->compute(s.data()), 3);
  EXPECT_EQ(h(LmCutConditionalEffects::PerAction), 4);
  EXPECT_EQ(h(LmCutConditionalEffects::ContextSplitting), 6);
  EXPECT_EQ(h(LmCutConditionalEffects::BestOfBoth), 6);
  const auto plan = planning::search(t, {SearchAlgorithm::AStar, HeuristicKind::LmCut, {}});
  ASSERT_EQ(plan.status, SearchStatus::Solved);
  EXPECT_EQ(plan.cost, 6);
}

TEST(Search, MemoryLimitIsReportedAsLimit) {
  const auto d = pddl::parse_domain(pddl::read_text_file(test::source_path("tests/core/data/blocksworld-domain.pddl")), "bw");
  const auto p = pddl::parse_problem(reverse_tower(9), "rev9", d);
  SearchConfig c{SearchAlgorithm::BreadthFirst, HeuristicKind::Blind, {}};
  c.limits.max_memory_bytes = 1 << 20;
  const auto o = planning::plan_problem(d, p, c);
  EXPECT_EQ(o.status, SearchStatus::LimitReached);
  EXPECT_EQ(o.limit_hit, "memory");
  EXPECT_GT(o.peak_search_memory_bytes, c.limits.max_memory_bytes);
  EXPECT_LT(o.peak_search_memory_bytes, 2 * c.limits.max_memory_bytes);  // stopped soon after crossing it
  c.limits.max_memory_bytes = 1ULL << 34;  // a limit that is not reached changes nothing
  c.algorithm = SearchAlgorithm::AStar;
  c.heuristic = HeuristicKind::LmCut;
  EXPECT_EQ(planning::plan_problem(d, p, c).status, SearchStatus::Solved);
}

TEST(Search, TheAutomaticHeuristicIsHmaxForThePapersDomainsAndLmCutForLargerTasks) {
  const auto pouring = run("scenarios/pouring/domain.pddl", "scenarios/pouring/problems/table2.pddl", {});
  EXPECT_EQ(pouring.heuristic, HeuristicKind::HMax);
  EXPECT_LE(pouring.num_actions, planning::kAutoLmCutFromActions);
  const auto d = pddl::parse_domain(pddl::read_text_file(test::source_path("tests/core/data/blocksworld-domain.pddl")), "bw");
  const auto p = pddl::parse_problem(reverse_tower(10), "rev10", d);
  const auto bw = planning::plan_problem(d, p, {});
  EXPECT_GT(bw.num_actions, planning::kAutoLmCutFromActions);
  EXPECT_EQ(bw.heuristic, HeuristicKind::LmCut);
  EXPECT_EQ(bw.plan.size(), 20U);
  EXPECT_EQ(planning::plan_problem(d, p, {SearchAlgorithm::AStar, HeuristicKind::HMax, {}}).heuristic, HeuristicKind::HMax);
}
