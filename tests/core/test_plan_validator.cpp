// The validator accepts correct plans and pinpoints the first wrong step of broken ones.
#include <gtest/gtest.h>

#include "core/pddl/pddl_error.hpp"
#include "core/planning/plan_validator.hpp"
#include "test_helpers.hpp"

using namespace octamp;
using planning::PlanStep;
using planning::validate_plan;

namespace {
struct Stacking : ::testing::Test {
  pddl::Domain d = test::domain_file("scenarios/stacking/domain.pddl");
  pddl::Problem p = test::problem_file("scenarios/stacking/problems/table2.pddl", d);
};
}  // namespace

TEST_F(Stacking, AcceptsThePapersTable2Plan) {
  // Table II of the paper, with its choice of table parts.
  const std::vector<PlanStep> plan = {
      {"pick-top", {"whiteb", "blueb"}},   {"place-top", {"whiteb", "tabler"}}, {"pick-top", {"blueb", "greenb"}},
      {"place-top", {"blueb", "tablel"}},  {"pick-top", {"greenb", "tablem"}},  {"place-top", {"greenb", "blueb"}},
      {"pick-top", {"whiteb", "tabler"}},  {"place-top", {"whiteb", "tablem"}}, {"pick-top", {"greenb", "blueb"}},
      {"place-top", {"greenb", "whiteb"}}, {"pick-top", {"blueb", "tablel"}},   {"place-top", {"blueb", "greenb"}}};
  const auto v = planning::validate_plan(d, p, plan);
  EXPECT_TRUE(v.valid) << v.message;
}

TEST_F(Stacking, RejectsAViolatedPrecondition) {
  const auto v = planning::validate_plan(d, p, {{"pick-top", {"greenb", "tablem"}}});
  EXPECT_FALSE(v.valid);
  EXPECT_EQ(v.failed_step, 0);
  EXPECT_NE(v.message.find("(on greenb air)"), std::string::npos) << v.message;
}

TEST_F(Stacking, RejectsUnknownActionsObjectsAndTypes) {
  EXPECT_NE(planning::validate_plan(d, p, {{"fly", {"whiteb"}}}).message.find("unknown action 'fly'"), std::string::npos);
  EXPECT_NE(planning::validate_plan(d, p, {{"pick-top", {"redb", "blueb"}}}).message.find("unknown object 'redb'"),
            std::string::npos);
  EXPECT_NE(planning::validate_plan(d, p, {{"pick-top", {"tablel", "blueb"}}}).message.find("not of type 'box'"),
            std::string::npos);
  EXPECT_NE(planning::validate_plan(d, p, {{"pick-top", {"whiteb"}}}).message.find("takes 2 argument(s)"),
            std::string::npos);
}

TEST_F(Stacking, RejectsAPlanThatMissesTheGoal) {
  const auto v = planning::validate_plan(d, p, {{"pick-top", {"whiteb", "blueb"}}, {"place-top", {"whiteb", "tabler"}}});
  EXPECT_FALSE(v.valid);
  EXPECT_EQ(v.failed_step, -1);
  EXPECT_NE(v.message.find("goal"), std::string::npos);
}

TEST(PlanFormat, RoundTripsThroughText) {
  const std::vector<PlanStep> plan = {{"pick-top", {"whiteb", "blueb"}}, {"place-top", {"whiteb", "tabler"}}};
  const std::string text = planning::format_plan(plan);
  EXPECT_NE(text.find("; cost = 2 (unit cost)"), std::string::npos);
  EXPECT_EQ(planning::parse_plan(text, "p.plan"), plan);
  EXPECT_THROW((void)planning::parse_plan("(pick-top a\n", "broken.plan"), pddl::PddlError);
}

// ---------------------------------------------------------------------------------------------
// ADL, costs and derived predicates, on the feature catalogue's tasks.

namespace {
struct Feature {
  pddl::Domain d;
  pddl::Problem p;
  explicit Feature(const std::string& name)
      : d(test::domain_file("tests/core/data/pddl_features/" + name + "/domain.pddl")),
        p(test::problem_file("tests/core/data/pddl_features/" + name + "/problem.pddl", d)) {}
};
}  // namespace

TEST(PlanValidator, DecidesConditionalEffectsInTheStateBeforeTheStep) {
  const Feature f("conditional-effects");
  // toggling l1 then l2 switches both: (on l1) comes on, (on l2) goes off
  EXPECT_TRUE(validate_plan(f.d, f.p, {{"toggle", {"l1"}}, {"toggle", {"l2"}}}).valid);
  // toggling l1 twice leaves it off: read in the new state, the second toggle would do nothing
  const auto twice = validate_plan(f.d, f.p, {{"toggle", {"l1"}}, {"toggle", {"l1"}}, {"toggle", {"l2"}}});
  EXPECT_FALSE(twice.valid);
  EXPECT_NE(twice.message.find("goal (on l1) does not hold"), std::string::npos) << twice.message;
}

TEST(PlanValidator, ComputesTheCostUnderTheMetricAndCountsStepsWithout) {
  const Feature costs("action-cost-functions");
  const auto v = validate_plan(costs.d, costs.p, {{"drive", {"a", "b"}}, {"drive", {"b", "d"}}});
  EXPECT_TRUE(v.valid) << v.message;
  EXPECT_EQ(v.cost, 10);  // (4 + 1) + (4 + 1)
  const Feature unit("costs-without-metric");
  const auto u = validate_plan(unit.d, unit.p, {{"honk", {}}, {"drive", {"a", "b"}}, {"drive", {"b", "c"}}});
  EXPECT_TRUE(u.valid) << u.message;
  EXPECT_EQ(u.cost, 3);
  EXPECT_EQ(planning::format_plan({{"honk", {}}}, 0, false), "(honk)\n; cost = 0 (general cost)\n");
}

TEST(PlanValidator, EvaluatesQuantifiersAndDerivedPredicates) {
  const Feature exists("existential-preconditions");
  const auto no_heavy = validate_plan(exists.d, exists.p, {{"train", {"r1"}}});
  EXPECT_FALSE(no_heavy.valid);
  EXPECT_NE(no_heavy.message.find("step 1 (train r1): precondition (exists (?b - box) (and (in ?b r1) (heavy ?b))) does not hold"),
            std::string::npos)
      << no_heavy.message;
  const Feature derived("derived-predicates");
  // b is not clear (c is on it): the derived (clear b) fails
  const auto blocked = validate_plan(derived.d, derived.p, {{"unstack", {"b", "a"}}});
  EXPECT_FALSE(blocked.valid);
  EXPECT_NE(blocked.message.find("precondition (clear b) does not hold"), std::string::npos) << blocked.message;
  const std::vector<PlanStep> plan = {{"unstack", {"c", "b"}}, {"putdown", {"c"}}, {"unstack", {"b", "a"}},
                                      {"putdown", {"b"}},      {"pickup", {"a"}},  {"stack", {"a", "c"}}};
  EXPECT_TRUE(validate_plan(derived.d, derived.p, plan).valid);
  // one step short: a is held, not above c; the derived goal atom fails
  const std::vector<PlanStep> short_plan(plan.begin(), plan.end() - 1);
  const auto s = validate_plan(derived.d, derived.p, short_plan);
  EXPECT_FALSE(s.valid);
  EXPECT_NE(s.message.find("goal (above a c) does not hold"), std::string::npos) << s.message;
}
