// The validator accepts correct plans and pinpoints the first wrong step of broken ones.
#include <gtest/gtest.h>

#include "core/pddl/pddl_error.hpp"
#include "core/planning/plan_validator.hpp"
#include "test_helpers.hpp"

using namespace octamp;
using planning::PlanStep;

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
