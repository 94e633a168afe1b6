// Search finds optimal plans with A*, valid plans with GBFS, and distinguishes proved
// unsolvable from limit reached.
#include <gtest/gtest.h>

#include "core/planning/grounder.hpp"
#include "core/planning/heuristics.hpp"
#include "core/planning/planner.hpp"
#include "core/planning/search.hpp"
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

/// A blocks-world problem with n blocks: a single tower 1..n reversed into n..1.
std::string reverse_tower(int n) {
  std::string objs, init = "(handempty) (ontable b1) (clear b" + std::to_string(n) + ")", goal;
  for (int i = 1; i <= n; ++i) objs += " b" + std::to_string(i);
  for (int i = 2; i <= n; ++i) init += " (on b" + std::to_string(i) + " b" + std::to_string(i - 1) + ")";
  for (int i = 1; i < n; ++i) goal += " (on b" + std::to_string(i) + " b" + std::to_string(i + 1) + ")";
  return "(define (problem rev) (:domain blocksworld) (:objects" + objs + " - block) (:init " + init +
         ") (:goal (and" + goal + ")))";
}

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
