// Grounding keeps exactly the reachable actions and drops static facts; the semi-naive
// reachability fixpoint gives the task the naive one gives, and Auto switches to it only where
// that is cheaper.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/pddl/parser.hpp"
#include "core/pddl/pddl_error.hpp"
#include "core/planning/grounder.hpp"
#include "core/planning/grounder_testing.hpp"
#include "core/planning/planner.hpp"
#include "core/statespace/blocks_world.hpp"
#include "core/statespace/initial_states.hpp"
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

namespace {

/// Every part of two ground tasks, in order: the order of actions, conditional effects and
/// axioms decides the search's tie-breaks, so a fixpoint that only found the same sets would
/// still change plans.
void expect_same_task(const planning::GroundTask& a, const planning::GroundTask& b, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(a.facts, b.facts);
  EXPECT_EQ(a.init, b.init);
  EXPECT_EQ(a.goal_pos, b.goal_pos);
  EXPECT_EQ(a.goal_neg, b.goal_neg);
  EXPECT_EQ(a.unreachable_goal, b.unreachable_goal);
  EXPECT_EQ(a.derived, b.derived);
  ASSERT_EQ(a.num_actions(), b.num_actions());
  for (std::size_t i = 0; i < a.actions.size(); ++i) {
    const auto& x = a.actions[i];
    const auto& y = b.actions[i];
    ASSERT_EQ(x.str(), y.str()) << "action " << i;
    EXPECT_EQ(x.pre, y.pre) << x.str();
    EXPECT_EQ(x.pre_neg, y.pre_neg) << x.str();
    EXPECT_EQ(x.add, y.add) << x.str();
    EXPECT_EQ(x.del, y.del) << x.str();
    EXPECT_EQ(x.cost, y.cost) << x.str();
    EXPECT_EQ(x.internal, y.internal) << x.str();
    ASSERT_EQ(x.conditional.size(), y.conditional.size()) << x.str();
    for (std::size_t k = 0; k < x.conditional.size(); ++k) {
      EXPECT_EQ(x.conditional[k].pre, y.conditional[k].pre) << x.str();
      EXPECT_EQ(x.conditional[k].pre_neg, y.conditional[k].pre_neg) << x.str();
      EXPECT_EQ(x.conditional[k].add, y.conditional[k].add) << x.str();
      EXPECT_EQ(x.conditional[k].del, y.conditional[k].del) << x.str();
    }
  }
  ASSERT_EQ(a.axioms.size(), b.axioms.size());
  for (std::size_t i = 0; i < a.axioms.size(); ++i) {
    EXPECT_EQ(a.axioms[i].head, b.axioms[i].head) << "axiom " << i;
    EXPECT_EQ(a.axioms[i].pre, b.axioms[i].pre) << "axiom " << i;
    EXPECT_EQ(a.axioms[i].pre_neg, b.axioms[i].pre_neg) << "axiom " << i;
    EXPECT_EQ(a.axioms[i].stratum, b.axioms[i].stratum) << "axiom " << i;
  }
}

/// The semi-naive fixpoint from the start, after one to three naive rounds, and by default
/// (naive rounds while they are cheap), each against the naive rounds to the end; returns the
/// semi-naive task.
planning::GroundTask expect_semi_naive_is_naive(const pddl::Domain& d, const pddl::Problem& p, const std::string& what) {
  using planning::detail::Fixpoint;
  const auto naive = planning::detail::ground(d, p, Fixpoint::naive());
  auto semi = planning::detail::ground(d, p, Fixpoint::semi_naive());
  expect_same_task(semi, naive, what + ", semi-naive");
  expect_same_task(planning::ground(d, p), naive, what + ", default");
  for (int rounds = 1; rounds <= 3; ++rounds)
    expect_same_task(planning::detail::ground(d, p, Fixpoint::switching_after(rounds)), naive,
                     what + ", semi-naive after " + std::to_string(rounds) + " naive rounds");
  return semi;
}

int count_named(const planning::GroundTask& t, const std::string& name) {
  return static_cast<int>(std::count_if(t.actions.begin(), t.actions.end(), [&](const auto& a) { return a.name == name; }));
}

int count_facts(const planning::GroundTask& t, const std::string& prefix) {
  return static_cast<int>(std::count_if(t.facts.begin(), t.facts.end(), [&](const std::string& f) { return f.rfind(prefix, 0) == 0; }));
}

/// Objects o0 … o{n-1} declared in `order`, a static chain o0 -> o1 -> … -> o{n-1} and its
/// end as the (target …).
std::string chain_problem(const std::string& domain, const std::vector<int>& order, const std::string& init) {
  std::string objects, links = " (target o" + std::to_string(order.size() - 1) + ")";
  for (int i : order) objects += " o" + std::to_string(i);
  for (std::size_t i = 0; i + 1 < order.size(); ++i)
    links += " (next o" + std::to_string(i) + " o" + std::to_string(i + 1) + ")";
  return "(define (problem c) (:domain " + domain + ") (:objects" + objects + ") (:init" + links + " " + init +
         ") (:goal (done)))";
}

}  // namespace

TEST(Grounder, SemiNaiveFixpointGivesTheNaiveTaskOnTheTestAndScenarioDomains) {
  const std::vector<std::pair<std::string, std::string>> files = {
      {"tests/core/data/blocksworld-domain.pddl", "tests/core/data/blocksworld-4.pddl"},
      {"tests/core/data/blocksworld-domain.pddl", "tests/core/data/blocksworld-unsolvable.pddl"},
      {"tests/core/data/gripper-domain.pddl", "tests/core/data/gripper-4balls.pddl"},
      {"scenarios/stacking/domain.pddl", "scenarios/stacking/problems/table2.pddl"},
      {"scenarios/pouring/domain.pddl", "scenarios/pouring/problems/table2.pddl"},
  };
  for (const auto& [df, pf] : files) {
    const auto d = test::domain_file(df);
    (void)expect_semi_naive_is_naive(d, test::problem_file(pf, d), pf);
  }
  int features = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::source_path("tests/core/data/pddl_features"))) {
    const std::string dir = "tests/core/data/pddl_features/" + entry.path().filename().string();
    const auto d = test::domain_file(dir + "/domain.pddl");
    (void)expect_semi_naive_is_naive(d, test::problem_file(dir + "/problem.pddl", d), dir);
    ++features;
  }
  EXPECT_GE(features, 15);
  for (const char* name : {"stacking", "pouring"}) {  // every initial state of the paper's domains
    const std::string task = name;
    const auto d = test::domain_file("scenarios/" + task + "/domain.pddl");
    const auto problems = test::task_state_problems(task, task, false);
    for (std::size_t i = 0; i < problems.size(); ++i) {
      const auto& text = problems[i];
      (void)expect_semi_naive_is_naive(d, pddl::parse_problem(text, task, d), task + " state " + std::to_string(i));
    }
  }
  const auto bw = test::domain_file("tests/core/data/blocksworld-domain.pddl");
  const auto t = expect_semi_naive_is_naive(bw, pddl::parse_problem(statespace::reverse_tower_problem(12), "rev", bw),
                                            "reversed tower of 12");
  // every pick-up and put-down, every stack and unstack (a block onto itself included: this
  // domain does not forbid it, and relaxed, nothing else does)
  EXPECT_EQ(t.num_actions(), 2 * 12 + 2 * 12 * 12);
}

TEST(Grounder, SemiNaiveFixpointFollowsChainsWhereEachFactNeedsTheOneFoundTheRoundBefore) {
  // Objects declared against the chain: the naive fixpoint's enumeration meets o{k+1} before
  // o{k} is reached, so it needs one round per link, and a semi-naive round that joined only
  // the facts of the first round (or only the initial ones) would stop at o1. The same chain
  // through an action, through the quantified conditional effect of an action that adds
  // nothing itself, through two actions that feed each other (the later one the earlier one's
  // precondition), and through a recursive derived predicate.
  const int n = 9;
  std::vector<int> backwards, forwards;
  for (int i = n; i-- > 0;) backwards.push_back(i);
  for (int i = 0; i < n; ++i) forwards.push_back(i);

  const auto step = pddl::parse_domain(R"((define (domain step) (:requirements :strips)
      (:predicates (next ?a ?b) (target ?a) (at ?a) (done))
      (:action go :parameters (?a ?b) :precondition (and (at ?a) (next ?a ?b)) :effect (at ?b))
      (:action finish :parameters (?a) :precondition (and (at ?a) (target ?a)) :effect (done))))",
                                       "step.pddl");
  const auto spread = pddl::parse_domain(R"((define (domain spread) (:requirements :adl)
      (:predicates (next ?a ?b) (target ?a) (lit ?a) (done))
      (:action spark :parameters (?a) :precondition (lit ?a)
        :effect (forall (?b) (when (next ?a ?b) (lit ?b))))
      (:action finish :parameters (?a) :precondition (and (lit ?a) (target ?a)) :effect (done))))",
                                         "spread.pddl");
  const auto relay = pddl::parse_domain(R"((define (domain relay) (:requirements :strips :disjunctive-preconditions)
      (:predicates (next ?a ?b) (target ?a) (odd ?a) (even ?a) (done))
      (:action to-odd :parameters (?a ?b) :precondition (and (even ?a) (next ?a ?b)) :effect (odd ?b))
      (:action to-even :parameters (?a ?b) :precondition (and (odd ?a) (next ?a ?b)) :effect (even ?b))
      (:action finish :parameters (?a) :precondition (and (target ?a) (or (odd ?a) (even ?a))) :effect (done))))",
                                        "relay.pddl");
  const auto derive = pddl::parse_domain(R"((define (domain derive) (:requirements :adl :derived-predicates)
      (:predicates (next ?a ?b) (target ?a) (source ?a) (flows ?a) (open ?a) (done))
      (:derived (flows ?b) (or (source ?b) (exists (?a) (and (flows ?a) (next ?a ?b)))))
      (:action unblock :parameters (?a) :precondition (flows ?a) :effect (open ?a))
      (:action finish :parameters (?a) :precondition (and (open ?a) (target ?a)) :effect (done))))",
                                         "derive.pddl");
  for (const auto* order : {&backwards, &forwards}) {
    const std::string how = order == &backwards ? "declared against the chain" : "declared along the chain";
    {
      const auto p = pddl::parse_problem(chain_problem("step", *order, "(at o0)"), "c.pddl", step);
      const auto t = expect_semi_naive_is_naive(step, p, "step, " + how);
      EXPECT_EQ(count_facts(t, "(at "), n) << how;
      EXPECT_EQ(count_named(t, "go"), n - 1) << how;
      EXPECT_EQ(count_named(t, "finish"), 1) << how;
      EXPECT_FALSE(t.unreachable_goal) << how;
    }
    {
      const auto p = pddl::parse_problem(chain_problem("spread", *order, "(lit o0)"), "c.pddl", spread);
      const auto t = expect_semi_naive_is_naive(spread, p, "spread, " + how);
      EXPECT_EQ(count_facts(t, "(lit "), n) << how;
      EXPECT_EQ(count_named(t, "spark"), n) << how;
      EXPECT_EQ(count_named(t, "finish"), 1) << how;
    }
    {
      const auto p = pddl::parse_problem(chain_problem("relay", *order, "(even o0)"), "c.pddl", relay);
      const auto t = expect_semi_naive_is_naive(relay, p, "relay, " + how);
      EXPECT_EQ(count_facts(t, "(odd ") + count_facts(t, "(even "), n) << how;
      EXPECT_EQ(count_named(t, "to-odd") + count_named(t, "to-even"), n - 1) << how;
      EXPECT_EQ(count_named(t, "finish"), 1) << how;
    }
    {
      const auto p = pddl::parse_problem(chain_problem("derive", *order, "(source o0)"), "c.pddl", derive);
      const auto t = expect_semi_naive_is_naive(derive, p, "derive, " + how);
      EXPECT_EQ(count_facts(t, "(flows "), n) << how;
      EXPECT_EQ(count_named(t, "unblock"), n) << how;
      EXPECT_EQ(count_named(t, "finish"), 1) << how;
      const auto o = planning::plan_problem(derive, p, {});
      ASSERT_EQ(o.status, planning::SearchStatus::Solved) << how;
      EXPECT_EQ(o.plan.size(), 2U) << how;
    }
  }
}

TEST(Grounder, SemiNaiveFixpointGivesTheNaiveTaskOnRandomGraphs) {
  // Random graphs with the objects declared in a random order, over rules that join two and
  // three fluent facts, a conditional effect with a fluent condition, a rule with a repeated
  // variable and a recursive axiom: the order in which facts arrive within and across the
  // naive rounds varies with each draw, and the ground tasks must still be the same.
  const auto d = pddl::parse_domain(R"((define (domain graph) (:requirements :adl :derived-predicates)
      (:types node)
      (:predicates (edge ?a ?b - node) (at ?a - node) (pair ?a ?b - node) (heard ?a - node)
                   (loop ?a - node) (linked ?a ?b - node) (done))
      (:derived (linked ?a ?b - node) (or (pair ?a ?b) (exists (?c - node) (and (linked ?a ?c) (pair ?c ?b)))))
      (:action move :parameters (?a ?b - node) :precondition (and (at ?a) (edge ?a ?b)) :effect (and (at ?b) (not (at ?a))))
      (:action mark :parameters (?a ?b - node) :precondition (and (at ?a) (at ?b) (edge ?b ?a)) :effect (pair ?a ?b))
      (:action self :parameters (?a - node) :precondition (pair ?a ?a) :effect (loop ?a))
      (:action ping :parameters (?a - node) :precondition (heard ?a)
        :effect (forall (?b - node) (when (and (edge ?a ?b) (pair ?b ?a)) (heard ?b))))
      (:action hear :parameters (?a ?b ?c - node) :precondition (and (linked ?a ?b) (linked ?b ?c) (at ?c))
        :effect (heard ?a))
      (:action finish :parameters (?a ?b - node) :precondition (and (heard ?a) (linked ?a ?b) (not (= ?a ?b))) :effect (done))))",
                                    "graph.pddl");
  std::mt19937 rng(13);
  int tasks_with_axioms = 0;
  for (int draw = 0; draw < 40; ++draw) {
    const int n = 6 + static_cast<int>(rng() % 7);
    std::vector<int> order(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
    for (int i = n - 1; i > 0; --i) std::swap(order[static_cast<std::size_t>(i)], order[rng() % static_cast<unsigned>(i + 1)]);
    std::string objects, init = " (at v" + std::to_string(order[0]) + ")";
    for (int i : order) objects += " v" + std::to_string(i);
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        if (rng() % 4 == 0) init += " (edge v" + std::to_string(a) + " v" + std::to_string(b) + ")";
    init += " (heard v" + std::to_string(rng() % static_cast<unsigned>(n)) + ")";
    const auto p = pddl::parse_problem("(define (problem g) (:domain graph) (:objects" + objects + " - node) (:init" +
                                           init + ") (:goal (done)))",
                                       "g.pddl", d);
    const auto t = expect_semi_naive_is_naive(d, p, "draw " + std::to_string(draw));
    if (!t.axioms.empty()) ++tasks_with_axioms;
  }
  EXPECT_GE(tasks_with_axioms, 20);  // the draws do reach the recursive rules
}

TEST(Grounder, AutoFixpointSwitchesOnlyWhereTheContinuationCostsLessThanARound) {
  // A wide task reaches most of its facts in the first round and needs one more that finds
  // nothing; turning semi-naive there joins each of those facts, which costs more than that
  // round (gripper of 60 balls: 9 % more instructions when the switch looked at the domain
  // alone). A reversed tower needs a round per block, each adding a few facts: it must still
  // switch early (80 blocks: 108 M instructions against 190 M naive).
  using planning::detail::Fixpoint;
  using planning::detail::FixpointTrace;
  const auto gd = test::domain_file("tests/core/data/gripper-domain.pddl");
  std::string objects = "rooma roomb left right", init = "(room rooma) (room roomb) (gripper left) (gripper right) "
                                                         "(at-robby rooma) (free left) (free right)";
  for (int i = 1; i <= 60; ++i) {
    const std::string ball = "ball" + std::to_string(i);
    objects += " " + ball;
    init += " (ball " + ball + ") (at " + ball + " rooma)";
  }
  const auto gp = pddl::parse_problem("(define (problem g60) (:domain gripper) (:objects " + objects + ") (:init " + init +
                                          ") (:goal (at ball1 roomb)))",
                                      "g60.pddl", gd);
  FixpointTrace trace;
  const auto t = planning::detail::ground(gd, gp, Fixpoint::automatic(), &trace);
  EXPECT_FALSE(trace.semi_naive);
  EXPECT_EQ(trace.naive_rounds, 2);
  EXPECT_EQ(t.num_actions(), 2 + 2 * 60 * 2 * 2);

  const auto bw = test::domain_file("tests/core/data/blocksworld-domain.pddl");
  const auto tower = pddl::parse_problem(statespace::reverse_tower_problem(80), "rev", bw);
  (void)planning::detail::ground(bw, tower, Fixpoint::automatic(), &trace);
  EXPECT_TRUE(trace.semi_naive);
  EXPECT_LE(trace.naive_rounds, 8) << "of the 81 the naive fixpoint needs";

  for (const char* name : {"stacking", "pouring"}) {  // cheap rounds: the paper's domains stay naive
    const std::string task = name;
    const auto d = test::domain_file("scenarios/" + task + "/domain.pddl");
    for (const auto& text : test::task_state_problems(task, task, false)) {
      (void)planning::detail::ground(d, pddl::parse_problem(text, task, d), Fixpoint::automatic(), &trace);
      EXPECT_FALSE(trace.semi_naive) << task;
    }
  }
  EXPECT_THROW((void)planning::detail::ground(gd, gp, Fixpoint::switching_after(-1)), std::invalid_argument);
}
