// Grounding keeps exactly the reachable actions and drops static facts.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/pddl/parser.hpp"
#include "core/planning/grounder.hpp"
#include "test_helpers.hpp"

using namespace octamp;

TEST(Grounder, StackingTable2HasOnlyTypedAndReachableActions) {
  const auto d = test::domain_file("scenarios/stacking/domain.pddl");
  const auto p = test::problem_file("scenarios/stacking/problems/table2.pddl", d);
  const auto t = planning::ground(d, p);
  // pick-top: 3 boxes x 5 other supports (a box never stands on itself: unreachable);
  // place-top likewise: 30 actions in all.
  EXPECT_EQ(t.num_actions(), 30);
  for (const auto& a : t.actions) {
    EXPECT_NE(a.args[0], "tablel");  // table parts are never moved
    EXPECT_NE(a.args[0], a.args[1]);
  }
  EXPECT_FALSE(t.unreachable_goal);
  EXPECT_EQ(t.goal_pos.size(), 6U);
}

TEST(Grounder, StaticPredicatesArePrunedAndNotFacts) {
  const auto d = test::domain_file("tests/core/data/gripper-domain.pddl");
  const auto p = test::problem_file("tests/core/data/gripper-4balls.pddl", d);
  const auto t = planning::ground(d, p);
  for (const auto& f : t.facts) {
    EXPECT_EQ(f.find("(room"), std::string::npos) << f;
    EXPECT_EQ(f.find("(ball"), std::string::npos) << f;
  }
  // move: 2 ordered pairs of distinct rooms; pick/drop: 4 balls x 2 rooms x 2 grippers each.
  EXPECT_EQ(t.num_actions(), 2 + 16 + 16);
}

TEST(Grounder, UnreachableGoalIsDetected) {
  const auto d = pddl::parse_domain(R"((define (domain u) (:predicates (a) (b) (c))
      (:action ab :parameters () :precondition (a) :effect (b))))",
                                    "u.pddl");
  const auto p = pddl::parse_problem("(define (problem u1) (:domain u) (:init (a)) (:goal (and (b) (c))))", "u1.pddl", d);
  const auto t = planning::ground(d, p);
  EXPECT_TRUE(t.unreachable_goal);
  EXPECT_EQ(t.num_actions(), 1);
}

TEST(Grounder, AddAfterDeleteAndNegativePreconditions) {
  const auto d = pddl::parse_domain(R"((define (domain n) (:requirements :strips :negative-preconditions)
      (:predicates (p) (q) (never))
      (:action flip :parameters () :precondition (and (not (q)) (not (never))) :effect (and (q) (not (q)) (not (p))))))",
                                    "n.pddl");
  const auto p = pddl::parse_problem("(define (problem n1) (:domain n) (:init (p)) (:goal (q)))", "n1.pddl", d);
  const auto t = planning::ground(d, p);
  ASSERT_EQ(t.num_actions(), 1);
  const auto& a = t.actions[0];
  const int q = t.find_fact("(q)");
  ASSERT_GE(q, 0);
  EXPECT_EQ(a.pre_neg, std::vector<int>{q});  // (never) is unreachable, so its negation is dropped
  EXPECT_TRUE(std::find(a.add.begin(), a.add.end(), q) != a.add.end());
  EXPECT_TRUE(std::find(a.del.begin(), a.del.end(), q) == a.del.end());  // add wins over delete
}
