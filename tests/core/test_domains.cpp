// For every valid initial state of both tasks: the A* (LM-cut) plan validates and is as
// short as the breadth-first optimum; greedy best-first plans validate too.
#include <gtest/gtest.h>

#include "core/planning/planner.hpp"
#include "core/statespace/initial_states.hpp"
#include "test_helpers.hpp"

using namespace octamp;
using planning::HeuristicKind;
using planning::SearchAlgorithm;
using planning::SearchStatus;

namespace {

class EveryInitialState : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(EveryInitialState, AStarIsOptimalAndGbfsValid) {
  const std::string task = GetParam();
  const auto d = test::domain_file("scenarios/" + task + "/domain.pddl");
  const auto problems = test::task_state_problems(task, task);
  std::size_t longest = 0;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const std::string name = task + "-" + std::to_string(i);
    const auto p = pddl::parse_problem(problems[i], name, d);
    const auto bfs = planning::plan_problem(d, p, {SearchAlgorithm::BreadthFirst, HeuristicKind::Blind, {}});
    const auto astar = planning::plan_problem(d, p, {SearchAlgorithm::AStar, HeuristicKind::LmCut, {}});
    const auto gbfs = planning::plan_problem(d, p, {SearchAlgorithm::Gbfs, HeuristicKind::FF, {}});
    ASSERT_EQ(bfs.status, SearchStatus::Solved) << name;
    ASSERT_EQ(astar.status, SearchStatus::Solved) << name;
    ASSERT_EQ(gbfs.status, SearchStatus::Solved) << name;
    EXPECT_EQ(astar.plan.size(), bfs.plan.size()) << name;
    const auto va = planning::validate_plan(d, p, astar.plan);
    const auto vg = planning::validate_plan(d, p, gbfs.plan);
    EXPECT_TRUE(va.valid) << name << ": " << va.message;
    EXPECT_TRUE(vg.valid) << name << ": " << vg.message;
    longest = std::max(longest, astar.plan.size());
  }
  RecordProperty("longest_optimal_plan", static_cast<int>(longest));
  EXPECT_GE(longest, task == "stacking" ? 12U : 9U);  // Table II's problems are among the states
}

INSTANTIATE_TEST_SUITE_P(Tasks, EveryInitialState, ::testing::Values("stacking", "pouring"));
