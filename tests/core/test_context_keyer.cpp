// Plan steps to action-context keys: the scenario's abstraction (stacking ignores box colours),
// SA keys on a_now alone, the schema target per operator, and schemata rebound to a new target.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iostream>

#include "core/execution/context_keyer.hpp"
#include "core/execution/task_planner.hpp"
#include "core/pddl/parser.hpp"
#include "core/planning/grounder.hpp"
#include "core/schema/schema_builder.hpp"
#include "tests/scratch_path.hpp"
#include "tests/core/keying_fixtures.hpp"

namespace {

using namespace octamp;
using schema::SymbolicAction;

const scenario::ScenarioSpec& stacking() { return test::stacking_spec(); }

std::vector<SymbolicAction> plan(std::initializer_list<const char*> steps) { return test::plan_of(steps); }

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
                        << context
                        << "initial_states: {reachable_from: scenarios/stacking/problems/table2.pddl, keep: [\"(in hand air)\"]}\n";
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

namespace {

/// Pouring, run 1's first problem of the six sequences at the moment its pour failed: the
/// bottle held by its side, the red cup upside down on the middle part, the white cup upright
/// on the left. The teacher could not carry the bottle over the red cup to pour left.
const std::vector<std::string>& bottleHeldRedUpsideDownInTheMiddle() {
  static const std::vector<std::string> atoms = [] {
    std::vector<std::string> a{"(in bottle water)", "(in hand bottle)",  "(on bottle air)",      "(side bottle hand)",
                               "(under bottle air)", "(on tabler air)",  "(under redc air)",     "(on redc tablem)",
                               "(on tablem redc)",   "(side redc air)",  "(under whitec tablel)", "(on tablel whitec)",
                               "(on whitec air)",    "(side whitec air)"};
    std::sort(a.begin(), a.end());
    return a;
  }();
  return atoms;
}

const scenario::ScenarioSpec& pouring() {
  static const auto spec = scenario::load_task_scenario("pouring", OCTAMP_SOURCE_DIR);
  return spec;
}

// Every state the plan passes through, with the action taken there.
std::vector<std::pair<std::vector<std::string>, SymbolicAction>> transitions(const execution::PlanResult& r,
                                                                             std::vector<std::string> state) {
  std::vector<std::pair<std::vector<std::string>, SymbolicAction>> out;
  for (const auto& a : r.plan) {
    out.emplace_back(state, a);
    state = execution::TaskPlanner::predict(r.task, a, state);
  }
  EXPECT_TRUE(execution::TaskPlanner::goal_holds(r.task, state));
  return out;
}

}  // namespace

TEST(TaskPlanner, ARefusedActionIsAvoidedWhereverTheTableIsLaidOutAsWhenItWasRefused) {
  const execution::TaskPlanner planner(pouring());
  const auto& held = bottleHeldRedUpsideDownInTheMiddle();
  const auto pour_left = SymbolicAction::parse("pour whitec bottle tablel");
  const std::vector<std::string> layout =
      execution::refusal_layout(held, pouring().table_parts);
  EXPECT_EQ(layout, (std::vector<std::string>{"(in hand bottle)", "(on tablel whitec)", "(on tablem redc)",
                                              "(on tabler air)", "(side bottle hand)"}));
  const auto first = planner.plan(held);
  ASSERT_EQ(first.status, planning::SearchStatus::Solved);
  ASSERT_FALSE(first.plan.empty());
  ASSERT_EQ(first.plan[0], pour_left) << "the shortest plan pours across the red cup";
  EXPECT_EQ(first.avoided, 0);

  const schemadb::RefusedAction refused{held, pour_left, "teacher: carry over: not reachable", {}};
  const auto laid_out_so = [&](const std::vector<std::string>& state) {
    return std::includes(state.begin(), state.end(), layout.begin(), layout.end());
  };
  const auto around = planner.plan(held, {refused});
  ASSERT_EQ(around.status, planning::SearchStatus::Solved);
  EXPECT_EQ(around.avoided, 1);
  EXPECT_FALSE(around.refusals_ignored);
  EXPECT_GT(around.plan.size(), first.plan.size()) << "the way around is longer";
  bool poured = false;
  for (const auto& [state, action] : transitions(around, held)) {
    EXPECT_FALSE(action == pour_left && laid_out_so(state)) << "the plan pours left across a cup on the middle part";
    poured = poured || action.name == "pour";
  }
  EXPECT_TRUE(poured);

  // the red cup standing upright on the middle part instead: the same layout, avoided too
  std::vector<std::string> upright = held;
  std::erase(upright, std::string("(on redc tablem)"));
  std::erase(upright, std::string("(under redc air)"));
  upright.insert(upright.end(), {"(under redc tablem)", "(on redc air)"});
  std::sort(upright.begin(), upright.end());
  ASSERT_EQ(planner.plan(upright).plan.front(), pour_left);
  const auto around_upright = planner.plan(upright, {refused});
  ASSERT_EQ(around_upright.status, planning::SearchStatus::Solved);
  for (const auto& [state, action] : transitions(around_upright, upright))
    EXPECT_FALSE(action == pour_left && laid_out_so(state));

  // a refusal with another layout (the middle part free, the red cup on the right) leaves this
  // plan alone: it never passes through that layout
  std::vector<std::string> red_right = held;
  std::erase_if(red_right, [](const std::string& f) { return f.find("redc") != std::string::npos; });
  std::erase(red_right, std::string("(on tabler air)"));
  red_right.insert(red_right.end(),
                   {"(under redc air)", "(on redc tabler)", "(on tabler redc)", "(side redc air)", "(on tablem air)"});
  std::sort(red_right.begin(), red_right.end());
  const auto unchanged = planner.plan(held, {{red_right, pour_left, "x", {}}});
  EXPECT_EQ(unchanged.avoided, 1);
  EXPECT_EQ(unchanged.plan, first.plan);
}

TEST(TaskPlanner, WhenNoPlanAvoidsTheRefusalsThePlanIgnoresThemRatherThanGivingUp) {
  const execution::TaskPlanner planner(pouring());
  const auto& held = bottleHeldRedUpsideDownInTheMiddle();
  const auto first = planner.plan(held);
  ASSERT_EQ(first.status, planning::SearchStatus::Solved);
  // refuse every action that can be taken from this state
  std::vector<schemadb::RefusedAction> all;
  for (const auto& a : first.task.actions) {
    if (a.internal) continue;
    const SymbolicAction action{a.name, a.args};
    try {
      (void)execution::TaskPlanner::predict(first.task, action, held);
      all.push_back({held, action, "refused", {}});
    } catch (const std::invalid_argument&) {
    }
  }
  ASSERT_GE(all.size(), 2U) << "pour left and put the bottle back, at least";
  const auto r = planner.plan(held, all);
  ASSERT_EQ(r.status, planning::SearchStatus::Solved);
  EXPECT_TRUE(r.refusals_ignored);
  EXPECT_EQ(r.avoided, static_cast<int>(all.size()));
  EXPECT_EQ(r.plan, first.plan);
  // a refusal naming an action this task does not have is left out, not an error
  const auto other = planner.plan(held, {{held, SymbolicAction::parse("pour nocup bottle tablel"), "x", {}}});
  EXPECT_EQ(other.avoided, 0);
  EXPECT_EQ(other.plan, first.plan);
}
