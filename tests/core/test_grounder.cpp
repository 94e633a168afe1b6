// Grounding keeps exactly the reachable actions and drops static facts.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/pddl/parser.hpp"
#include "core/pddl/pddl_error.hpp"
#include "core/planning/grounder.hpp"
#include "core/planning/planner.hpp"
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

namespace {

// Legal PDDL features in one domain: typed constants, a subtype, nested `and`, an empty
// precondition, a parameterless action, an untyped parameter and untyped objects in a typed
// domain (type `object`), equality with a variable, a negated static predicate.
const char* kFeatureDomain = R"((define (domain feat)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types vehicle place - object truck - vehicle)
  (:constants depot - place)
  (:predicates (at ?v - vehicle ?p - place) (road ?a - place ?b - place) (ready)
               (visited ?p - place) (tagged ?x) (broken ?v - vehicle))
  (:action start :parameters () :precondition () :effect (ready))
  (:action drive
    :parameters (?v - vehicle ?a - place ?b - place)
    :precondition (and (ready) (and (at ?v ?a) (and (road ?a ?b))) (not (= ?a ?b)) (not (broken ?v)))
    :effect (and (not (at ?v ?a)) (at ?v ?b) (visited ?b)))
  (:action tag :parameters (?x) :precondition (and (not (tagged ?x))) :effect (tagged ?x))
  (:action park :parameters (?v - truck) :precondition (at ?v depot) :effect (not (ready))))
)";

}  // namespace

TEST(Grounder, LegalFeaturesGroundAndPlanCorrectly) {
  const auto d = pddl::parse_domain(kFeatureDomain, "feat.pddl");
  const auto p = pddl::parse_problem(R"((define (problem f1) (:domain feat)
      (:objects t1 - truck t2 - truck a b - place thing)
      (:init (at t1 a) (road a b) (road b depot) (road a b) (road depot depot) (road b a)
             (at t2 a) (broken t2) (at t1 a))
      (:goal (and (at t1 depot) (visited b) (tagged thing) (not (ready)) (not (= a b))))))",
                                     "f1.pddl", d);
  EXPECT_EQ(p.init.size(), 7U);  // duplicates dropped
  const auto t = planning::ground(d, p);
  EXPECT_FALSE(t.unreachable_goal);
  int drives = 0, tags = 0, parks = 0;
  for (const auto& a : t.actions) {
    if (a.name == "drive") {
      ++drives;
      EXPECT_EQ(a.args[0], "t1");          // t2 is broken (a static fact)
      EXPECT_NE(a.args[1], a.args[2]);     // (road depot depot) is ruled out by (not (= ?a ?b))
    }
    if (a.name == "tag") ++tags;
    if (a.name == "park") ++parks;
  }
  EXPECT_EQ(drives, 3);  // a->b, b->depot, b->a
  EXPECT_EQ(tags, 6);    // every object, the constant depot included
  EXPECT_EQ(parks, 1);   // only t1 can reach the depot
  EXPECT_EQ(t.goal_neg.size(), 1U);
  for (auto h : {planning::HeuristicKind::HMax, planning::HeuristicKind::LmCut}) {
    const auto o = planning::plan_problem(d, p, {planning::SearchAlgorithm::AStar, h, {}});
    ASSERT_EQ(o.status, planning::SearchStatus::Solved);
    EXPECT_EQ(o.plan.size(), 5U);  // start, drive a b, drive b depot, tag thing, park t1
    const auto v = planning::validate_plan(d, p, o.plan);
    EXPECT_TRUE(v.valid) << v.message;
  }
}

TEST(Grounder, AxiomsThatNegateThemselvesCannotBeStratified) {
  const auto d = pddl::parse_domain(R"((define (domain ns) (:requirements :adl :derived-predicates)
      (:predicates (p) (q) (r))
      (:derived (q) (not (r)))
      (:derived (r) (q))
      (:action a :parameters () :precondition (q) :effect (p))))",
                                    "ns.pddl");
  const auto p = pddl::parse_problem("(define (problem ns1) (:domain ns) (:init) (:goal (p)))", "ns1.pddl", d);
  try {
    (void)planning::ground(d, p);
    FAIL() << "expected a PddlError";
  } catch (const pddl::PddlError& e) {
    EXPECT_NE(std::string(e.what()).find("ns.pddl:3:8: error: derived predicate"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cannot be stratified"), std::string::npos) << e.what();
  }
}

TEST(Grounder, ConditionalAndQuantifiedEffectsStayConditionalAndDisjunctiveGoalsBecomeInternalActions) {
  const auto d = test::domain_file("tests/core/data/pddl_features/universal-effects/domain.pddl");
  const auto p = test::problem_file("tests/core/data/pddl_features/universal-effects/problem.pddl", d);
  const auto t = planning::ground(d, p);
  int moves = 0;
  for (const auto& a : t.actions) {
    if (a.name != "move") continue;
    ++moves;
    ASSERT_EQ(a.conditional.size(), 2U) << a.str();  // one per portable: (in p1), (in p2)
    for (const auto& e : a.conditional) {
      EXPECT_EQ(e.pre.size(), 1U);
      EXPECT_EQ(e.add.size(), 1U);
      EXPECT_EQ(e.del.size(), 1U);
    }
  }
  EXPECT_EQ(moves, 2);  // home -> office and back; (= ?from ?to) pruned the other two
  const auto dg = test::domain_file("tests/core/data/pddl_features/adl-goal/domain.pddl");
  const auto pg = test::problem_file("tests/core/data/pddl_features/adl-goal/problem.pddl", dg);
  const auto tg = planning::ground(dg, pg);
  ASSERT_EQ(tg.goal_pos.size(), 1U);
  EXPECT_EQ(tg.facts[static_cast<std::size_t>(tg.goal_pos[0])], "<goal reached>");
  const auto internal = std::count_if(tg.actions.begin(), tg.actions.end(), [](const auto& a) { return a.internal; });
  EXPECT_EQ(internal, 3);  // one per lamp that may be the one on (the red ones off in each)
  const auto o = planning::plan_problem(dg, pg, {});
  ASSERT_EQ(o.status, planning::SearchStatus::Solved);
  EXPECT_EQ(o.plan.size(), 2U);  // the internal goal action is not a plan step
}

TEST(Grounder, ACostFunctionWithoutAValueInInitIsALocatedError) {
  const auto d = pddl::parse_domain(R"((define (domain c) (:requirements :strips :action-costs)
      (:predicates (at ?p) (road ?a ?b))
      (:functions (total-cost) (len ?a ?b))
      (:action go :parameters (?a ?b) :precondition (and (at ?a) (road ?a ?b))
        :effect (and (at ?b) (not (at ?a)) (increase (total-cost) (len ?a ?b))))))",
                                    "c.pddl");
  const auto p = pddl::parse_problem(R"((define (problem c1) (:domain c) (:objects x y z)
      (:init (at x) (road x y) (road y z) (= (len x y) 3)) (:goal (at z)) (:metric minimize (total-cost))))",
                                     "c1.pddl", d);
  try {
    (void)planning::ground(d, p);
    FAIL() << "expected a PddlError";
  } catch (const pddl::PddlError& e) {
    EXPECT_NE(std::string(e.what()).find("c.pddl:5:67: error: the cost of (go y z) needs (len y z), which the :init of 'c1.pddl' does not give"),
              std::string::npos)
        << e.what();
  }
  // without the metric the costs are not read, so the missing value does not matter
  const auto unit = pddl::parse_problem(R"((define (problem c2) (:domain c) (:objects x y z)
      (:init (at x) (road x y) (road y z)) (:goal (at z))))",
                                        "c2.pddl", d);
  const auto t = planning::ground(d, unit);
  EXPECT_TRUE(t.is_unit_cost());
}

TEST(Grounder, ActionsWithMoreBindingsThanA64BitKeyHoldAreGroundedWithVectorKeys) {
  // 12 parameters over 50 objects: 50^12 > 2^64, so bindings are kept as vectors (this used
  // to be refused: caldera and organic-synthesis of the IPC need it); a static chain keeps
  // the enumeration small: 50 - 11 windows of 12 consecutive objects.
  std::string params, pre;
  for (int i = 1; i <= 12; ++i) params += " ?a" + std::to_string(i);
  for (int i = 1; i < 12; ++i) pre += " (next ?a" + std::to_string(i) + " ?a" + std::to_string(i + 1) + ")";
  const auto d = pddl::parse_domain("(define (domain w) (:requirements :strips) (:predicates (next ?x ?y) (done ?x))\n"
                                    " (:action mark :parameters (" + params + ") :precondition (and" + pre +
                                        ") :effect (done ?a1)))",
                                    "w.pddl");
  std::string objects, init;
  for (int i = 1; i <= 50; ++i) objects += " o" + std::to_string(i);
  for (int i = 1; i < 50; ++i) init += " (next o" + std::to_string(i) + " o" + std::to_string(i + 1) + ")";
  const auto p = pddl::parse_problem("(define (problem w1) (:domain w) (:objects" + objects + ") (:init" + init +
                                         ") (:goal (and (done o1) (done o39))))",
                                     "w1.pddl", d);
  const auto t = planning::ground(d, p);
  EXPECT_EQ(t.num_actions(), 39);
  const auto o = planning::plan_problem(d, p, {});
  ASSERT_EQ(o.status, planning::SearchStatus::Solved);
  EXPECT_EQ(o.plan.size(), 2U);
}

TEST(Grounder, AUniversalConditionOverADisjunctionBecomesADerivedPredicateNotMillionsOfActions) {
  // (forall (?x) (imply (red ?x) (done ?x))) over 20 objects: expanded and multiplied out it
  // has 2^20 disjuncts (refused above 100,000); compiled into a derived predicate, as Fast
  // Downward's translator does, it grounds to one finish action and a rule per object.
  const auto d = pddl::parse_domain(R"((define (domain u) (:requirements :adl)
      (:predicates (red ?x) (done ?x) (finished))
      (:action do :parameters (?x) :precondition (not (done ?x)) :effect (done ?x))
      (:action finish :parameters () :precondition (forall (?x) (imply (red ?x) (done ?x))) :effect (finished))))",
                                    "u.pddl");
  std::string objects, init;
  for (int i = 0; i < 20; ++i) {
    objects += " o" + std::to_string(i);
    if (i % 3 == 0) init += " (red o" + std::to_string(i) + ")";
  }
  const auto p = pddl::parse_problem("(define (problem u1) (:domain u) (:objects" + objects + ") (:init" + init +
                                         ") (:goal (finished)))",
                                     "u1.pddl", d);
  const auto t = planning::ground(d, p);
  EXPECT_EQ(std::count_if(t.actions.begin(), t.actions.end(), [](const auto& a) { return a.name == "finish"; }), 1);
  EXPECT_EQ(t.axioms.size(), 7U);  // new-axiom@0 <- (red o) and not (done o), for the 7 red objects
  const auto o = planning::plan_problem(d, p, {});
  ASSERT_EQ(o.status, planning::SearchStatus::Solved);
  EXPECT_EQ(o.plan.size(), 8U);  // the 7 red objects done, then finish
  EXPECT_TRUE(planning::validate_plan(d, p, o.plan).valid);
}
