// Symbolic actions and action-context keys: parsing, printing, abstraction, plan contexts.
#include <gtest/gtest.h>

#include "core/schema/symbolic_action.hpp"

namespace octamp::schema {
namespace {

TEST(SymbolicAction, ParsesAndPrintsLowerCase) {
  const auto a = SymbolicAction::parse("  Pick-Top whiteB  blueB ");
  EXPECT_EQ(a.name, "pick-top");
  EXPECT_EQ(a.args, (std::vector<std::string>{"whiteb", "blueb"}));
  EXPECT_EQ(a.str(), "pick-top whiteb blueb");
  EXPECT_EQ(SymbolicAction::parse("(pick-top whiteb blueb)"), a);
  EXPECT_TRUE(SymbolicAction::parse("").empty());
  EXPECT_TRUE(SymbolicAction::parse("()").empty());
  EXPECT_TRUE(SymbolicAction::parse(" - ").empty());
}

TEST(SymbolicAction, RejectsBadText) {
  EXPECT_THROW((void)SymbolicAction::parse("(pick-top whiteb"), std::invalid_argument);
  EXPECT_THROW((void)SymbolicAction::parse("pick|top"), std::invalid_argument);
}

TEST(ActionContextKey, ContextAtPlanStepsAndEnds) {
  const std::vector<SymbolicAction> plan{SymbolicAction::parse("place-top cup table"),
                                         SymbolicAction::parse("pick-side bottle table"),
                                         SymbolicAction::parse("pour water bottle cup")};
  const auto middle = context_at(plan, 1);
  EXPECT_EQ(middle.pre, plan[0]);
  EXPECT_EQ(middle.now, plan[1]);
  EXPECT_EQ(middle.post, plan[2]);
  EXPECT_EQ(middle.str(), "place-top cup table | pick-side bottle table | pour water bottle cup");
  EXPECT_TRUE(context_at(plan, 0).pre.empty());
  EXPECT_TRUE(context_at(plan, 2).post.empty());
  EXPECT_EQ(context_at(plan, 2).str(), "pick-side bottle table | pour water bottle cup | -");
  EXPECT_THROW((void)context_at(plan, 3), std::out_of_range);
}

TEST(ActionContextKey, AbstractionIgnoresBoxColours) {
  const auto colours = abstraction_from_map({{"whiteb", "box"}, {"blueb", "box"}, {"greenb", "box"}});
  const std::vector<SymbolicAction> a{SymbolicAction::parse("pick-top whiteb tablem"),
                                      SymbolicAction::parse("place-top blueb tabler")};
  const std::vector<SymbolicAction> b{SymbolicAction::parse("pick-top greenb tablem"),
                                      SymbolicAction::parse("place-top whiteb tabler")};
  EXPECT_NE(context_at(a, 0), context_at(b, 0));
  EXPECT_EQ(abstract(context_at(a, 0), colours), abstract(context_at(b, 0), colours));
  EXPECT_EQ(abstract(context_at(a, 0), colours).now.str(), "pick-top box tablem");
  EXPECT_EQ(abstract(context_at(a, 0), identity_abstraction()), context_at(a, 0));
}

TEST(ActionContextKey, SingleActionKeyDiffersFromPlanOfOneStep) {
  const std::vector<SymbolicAction> plan{SymbolicAction::parse("pick-side bottle table")};
  const auto context = context_at(plan, 0);
  const auto single = ActionContextKey::single_action(plan[0]);
  EXPECT_NE(context, single);
  EXPECT_NE(schema_label(context), schema_label(single));
  EXPECT_EQ(schema_label(context), "none__pick-side_bottle_table__none");
  EXPECT_EQ(single.str(), "* | pick-side bottle table | *");
}

}  // namespace
}  // namespace octamp::schema
