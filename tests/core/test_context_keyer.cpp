// Plan steps to action-context keys: the scenario's abstraction (stacking ignores box colours),
// SA keys on a_now alone, the schema target per operator, and schemata rebound to a new target.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "core/execution/context_keyer.hpp"
#include "core/execution/task_planner.hpp"
#include "core/pddl/parser.hpp"
#include "core/planning/grounder.hpp"
#include "core/schema/schema_builder.hpp"
#include "tests/scratch_path.hpp"

namespace {

using namespace octamp;
using schema::SymbolicAction;

const scenario::ScenarioSpec& stacking() {
  static const auto spec = scenario::load_task_scenario("stacking", OCTAMP_SOURCE_DIR);
  return spec;
}

std::vector<SymbolicAction> plan(std::initializer_list<const char*> steps) {
  std::vector<SymbolicAction> p;
  for (const char* s : steps) p.push_back(SymbolicAction::parse(s));
  return p;
}

}  // namespace

TEST(ContextKeyer, StackingKeysIgnoreBoxColoursButKeepTableParts) {
  const execution::ContextKeyer keyer(stacking(), schema::KeyKind::Context);
  const auto p = plan({"pick-top whiteb blueb", "place-top whiteb tablel", "pick-top blueb greenb"});
  const auto k = keyer.key_at(p, 1);
  EXPECT_EQ(k.lookup.str(), "pick-top box box | place-top box tablel | pick-top box box");
  EXPECT_EQ(k.observed.str(), "pick-top whiteb blueb | place-top whiteb tablel | pick-top blueb greenb");
  EXPECT_EQ(keyer.key_at(p, 0).lookup.pre.str(), "");
  EXPECT_EQ(keyer.key_at(p, 2).lookup.post.str(), "");
  // another colour in the same context gives the same key
  const auto q = plan({"pick-top greenb whiteb", "place-top greenb tablel", "pick-top whiteb blueb"});
  EXPECT_EQ(keyer.key_at(q, 1).lookup, k.lookup);
}

TEST(ContextKeyer, SingleActionKeysDropTheNeighbours) {
  const execution::ContextKeyer keyer(stacking(), schema::KeyKind::SingleAction);
  const auto p = plan({"pick-top whiteb blueb", "place-top whiteb tablel"});
  EXPECT_EQ(keyer.key_at(p, 1).lookup.str(), "* | place-top box tablel | *");
  EXPECT_EQ(keyer.key_at(p, 1).lookup, keyer.key_at(plan({"place-top blueb tablel"}), 0).lookup);
}

TEST(ContextKeyer, TheTargetIsTheScenariosArgument) {
  const execution::ContextKeyer keyer(stacking(), schema::KeyKind::Context);
  EXPECT_EQ(keyer.target_object(SymbolicAction::parse("pick-top whiteb blueb")), "whiteb");
  EXPECT_EQ(keyer.target_object(SymbolicAction::parse("place-top whiteb blueb")), "blueb");
  EXPECT_THROW((void)keyer.target_object(SymbolicAction::parse("place-top whiteb")), std::invalid_argument);
  const auto pouring = scenario::load_task_scenario("pouring", OCTAMP_SOURCE_DIR);
  const execution::ContextKeyer p(pouring, schema::KeyKind::Context);
  EXPECT_EQ(p.target_object(SymbolicAction::parse("pour whitec bottle tablem")), "whitec");
  EXPECT_EQ(p.target_object(SymbolicAction::parse("cover redc bottle tabler")), "bottle");
  EXPECT_EQ(p.key_at(plan({"pour whitec bottle tablem"}), 0).lookup.str(), "- | pour whitec bottle tablem | -");
}

TEST(ContextKeyer, ABadContextSectionNamesTheFileAndLine) {
  const std::string file = test::scratch_path("context.yaml").string();
  auto write = [&](const std::string& context) {
    std::ofstream(file) << "task: stacking\nscene: models/scenes/stacking.xml\ndomain: scenarios/stacking/domain.pddl\n"
                           "goal: scenarios/stacking/goal.pddl\ntable_parts: [tablel, tablem, tabler]\nobjects:\n"
                           "  - {name: whiteb, type: box, body: whiteB}\n  - {name: blueb, type: box, body: blueB}\n"
                           "  - {name: greenb, type: box, body: greenB}\n"
                        << context;
  };
  write("context:\n  schema_targets:\n    pick-up: 1\n");
  try {
    (void)scenario::load_scenario(file, OCTAMP_SOURCE_DIR);
    FAIL();
  } catch (const scenario::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find(file + ":12:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'pick-up'"), std::string::npos) << e.what();
  }
  write("context:\n  schema_targets:\n    pick-top: 3\n");
  EXPECT_THROW((void)scenario::load_scenario(file, OCTAMP_SOURCE_DIR), scenario::ScenarioError);
  write("context:\n  abstract_types: [cup]\n");
  EXPECT_THROW((void)scenario::load_scenario(file, OCTAMP_SOURCE_DIR), scenario::ScenarioError);
  write("context:\n  colours: [white]\n");
  EXPECT_THROW((void)scenario::load_scenario(file, OCTAMP_SOURCE_DIR), scenario::ScenarioError);
}

namespace {

/// The stacking scene with one box on each part: white left, blue middle, green right.
const std::vector<std::string>& oneBoxPerPart() {
  static const std::vector<std::string> atoms{"(in hand air)",      "(on blueb air)",       "(on greenb air)",
                                              "(on tablel whiteb)", "(on tablem blueb)",    "(on tabler greenb)",
                                              "(on whiteb air)",    "(under blueb tablem)", "(under greenb tabler)",
                                              "(under whiteb tablel)"};
  return atoms;
}

}  // namespace

TEST(TaskPlanner, PredictsTheOperatorsEffectsOnTheObservedState) {
  const execution::TaskPlanner planner(stacking());
  const std::vector<std::string>& init = oneBoxPerPart();
  const auto r = planner.plan(init);
  ASSERT_EQ(r.status, planning::SearchStatus::Solved);
  ASSERT_FALSE(r.plan.empty());
  const auto next = execution::TaskPlanner::predict(r.task, r.plan[0], init);
  EXPECT_NE(next, init);
  EXPECT_TRUE(std::binary_search(next.begin(), next.end(), "(in hand " + r.plan[0].args[0] + ")"));
  EXPECT_FALSE(execution::TaskPlanner::goal_holds(r.task, init));
  EXPECT_THROW((void)execution::TaskPlanner::predict(r.task, SymbolicAction::parse("place-top whiteb blueb"), init),
               std::invalid_argument);
  auto state = init;
  for (const auto& a : r.plan) state = execution::TaskPlanner::predict(r.task, a, state);
  EXPECT_TRUE(execution::TaskPlanner::goal_holds(r.task, state));
}

TEST(TaskPlanner, ADisjunctiveGoalIsPlannedWithoutItsGoalTestAndObservedThroughIt) {
  // either box on the other: the grounder compiles the 'or' into an internal goal-test action,
  // which is no step for the robot and whose goal fact no observation contains
  scenario::ScenarioSpec spec = stacking();
  const std::string goal = test::scratch_path("either.pddl").string();
  std::ofstream(goal) << "(:goal (or (on blueb whiteb) (on greenb whiteb)))\n";
  spec.goal = goal;
  const execution::TaskPlanner planner(spec);
  const std::vector<std::string>& init = oneBoxPerPart();
  const auto r = planner.plan(init);
  ASSERT_EQ(r.status, planning::SearchStatus::Solved);
  ASSERT_EQ(r.plan.size(), 2U) << "a pick and a place";
  EXPECT_TRUE(std::any_of(r.task.actions.begin(), r.task.actions.end(), [](const auto& a) { return a.internal; }));
  EXPECT_FALSE(execution::TaskPlanner::goal_holds(r.task, init));
  auto state = init;
  for (const auto& a : r.plan) state = execution::TaskPlanner::predict(r.task, a, state);
  EXPECT_TRUE(execution::TaskPlanner::goal_holds(r.task, state));
}

TEST(TaskPlanner, ConditionalEffectsArePredictedFromTheStateBefore) {
  const pddl::Domain d = pddl::parse_domain(
      "(define (domain lamp) (:requirements :strips :conditional-effects :negative-preconditions)\n"
      " (:predicates (on) (lit) (seen))\n"
      " (:action flip :parameters () :effect (and (when (on) (not (on))) (when (not (on)) (on))\n"
      "                                           (when (on) (seen)))))",
      "lamp.pddl");
  const pddl::Problem p = pddl::parse_problem("(define (problem l) (:domain lamp) (:init (on)) (:goal (not (on))))", "l.pddl", d);
  const planning::GroundTask task = planning::ground(d, p);
  const auto flip = SymbolicAction::parse("flip");
  EXPECT_EQ(execution::TaskPlanner::predict(task, flip, {"(on)"}), (std::vector<std::string>{"(seen)"}));
  EXPECT_EQ(execution::TaskPlanner::predict(task, flip, {}), (std::vector<std::string>{"(on)"}));
  EXPECT_EQ(execution::TaskPlanner::adds(task, flip, {"(on)"}), (std::vector<std::string>{"(seen)"}));
  EXPECT_EQ(execution::TaskPlanner::adds(task, flip, {}), (std::vector<std::string>{"(on)"}));
  EXPECT_TRUE(execution::TaskPlanner::goal_holds(task, {"(seen)"}));
  EXPECT_FALSE(execution::TaskPlanner::goal_holds(task, {"(on)"}));
}

TEST(BindTarget, RenamesTheObjectAndKeepsTheSegmentChain) {
  schema::Schema s = schema::make_abstract_schema("m", "whiteb", {"on(whiteb, air)"});
  schema::Behaviour s1;
  s1.label = "m_s1";
  s1.object = "whiteb";
  s1.post_conditions = {"m_s1(whiteb).done"};
  schema::Behaviour s2;
  s2.label = "m_s2";
  s2.object = "whiteb";
  s2.releasers = {"m_s1(whiteb).done"};
  s2.post_conditions = {"m_s2(whiteb).done", "on(whiteb, air)"};
  s.root.children = {s1, s2};
  const schema::Schema b = schema::bind_target(s, "blueb");
  EXPECT_EQ(b.root.object, "blueb");
  EXPECT_EQ(b.root.children[1].object, "blueb");
  EXPECT_EQ(b.root.children[1].releasers[0], "m_s1(blueb).done");
  EXPECT_EQ(b.root.children[1].releasers[0], b.root.children[0].done_condition());
  EXPECT_EQ(b.root.children[1].post_conditions[1], "on(whiteb, air)");  // the planner's condition text stays
  EXPECT_EQ(schema::bind_target(s, "whiteb"), s);
}
