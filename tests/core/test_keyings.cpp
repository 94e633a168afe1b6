// The built-in keyings: what each key of a plan step is made of, the window keys' text and
// their way through the database's columns, and the names a command line accepts.
#include <gtest/gtest.h>

#include <stdexcept>

#include "core/execution/context_keyer.hpp"
#include "core/execution/keyings.hpp"
#include "tests/core/keying_fixtures.hpp"

namespace {

using namespace octamp;
using schema::SymbolicAction;

const scenario::ScenarioSpec& stacking() { return test::stacking_spec(); }

std::vector<SymbolicAction> plan(std::initializer_list<const char*> steps) { return test::plan_of(steps); }

const std::vector<SymbolicAction>& five() {
  static const auto p = plan({"pick-top whiteb blueb", "place-top whiteb tablel", "pick-top blueb greenb",
                              "place-top blueb tabler", "pick-top greenb tablem"});
  return p;
}

// the lookup key of step t under a built-in keying, with the scenario's own abstraction
std::string key(const std::string& name, std::size_t t, std::optional<std::map<std::string, std::string>> classes = std::nullopt) {
  const execution::KeyingChoice c = execution::keying_by_name(name);
  const execution::ContextKeyer keyer(stacking(), c.kind, c.keying, std::move(classes));
  return keyer.key_at(five(), t).lookup.str();
}

}  // namespace

TEST(Keyings, ThePapersTwoKeepTheirKeys) {
  EXPECT_EQ(key("ac", 1), "pick-top box box | place-top box tablel | pick-top box box");
  EXPECT_EQ(key("sa", 1), "* | place-top box tablel | *");
  EXPECT_FALSE(execution::keying_by_name("ac").keying);
  EXPECT_EQ(execution::keying_by_name("sa").kind, schema::KeyKind::SingleAction);
}

TEST(Keyings, NeighboursByOperatorKeepOnlyTheNeighboursOperators) {
  EXPECT_EQ(key("ac-operators", 1), "pick-top | place-top box tablel | pick-top");
  EXPECT_EQ(key("ac-operators", 0), "- | pick-top box box | place-top");
  EXPECT_EQ(key("ac-operators", 4), "place-top | pick-top box tablem | -");
}

TEST(Keyings, LabelsKeepEveryObjectsOwnName) {
  EXPECT_EQ(key("ac-labels", 1), "pick-top whiteb blueb | place-top whiteb tablel | pick-top blueb greenb");
}

TEST(Keyings, ShapeClassesReplaceTheLabelsTheSceneGroups) {
  const std::map<std::string, std::string> classes{{"whiteb", "box"}, {"blueb", "box"}, {"tablel", "tablepart"},
                                                   {"tablem", "tablepart"}, {"tabler", "tablepart"}};
  // greenb has a shape of its own here: it keeps its label
  EXPECT_EQ(key("ac-classes", 2, classes), "place-top box tablepart | pick-top box greenb | place-top box tablepart");
  // without the scene's classes the keying cannot key: an error, not the labels in disguise
  EXPECT_THROW((void)key("ac-classes", 2), std::logic_error);
}

TEST(Keyings, AWindowOfKActionsReachesKStepsEachWayAndStopsAtThePlansEnds) {
  EXPECT_EQ(key("ac-window-2", 2),
            "pick-top box box ; place-top box tablel | pick-top box box | place-top box tabler ; pick-top box tablem");
  EXPECT_EQ(key("ac-window-2", 0), "- | pick-top box box | place-top box tablel ; pick-top box box");
  EXPECT_EQ(key("ac-window-3", 4), "place-top box tablel ; pick-top box box ; place-top box tabler | pick-top box tablem | -");
  EXPECT_EQ(key("ac-plan", 1),
            "pick-top box box | place-top box tablel | pick-top box box ; place-top box tabler ; pick-top box tablem");
  // a plan of three steps has nothing beyond the neighbours: the window key is the paper's
  const auto p = plan({"pick-top whiteb blueb", "place-top whiteb tablel", "pick-top blueb greenb"});
  const execution::KeyingChoice w = execution::keying_by_name("ac-window-2");
  const execution::ContextKeyer wide(stacking(), w.kind, w.keying), paper(stacking(), schema::KeyKind::Context);
  EXPECT_EQ(wide.key_at(p, 1).lookup, paper.key_at(p, 1).lookup);
  EXPECT_EQ(schema::schema_label(wide.key_at(p, 1).lookup), schema::schema_label(paper.key_at(p, 1).lookup));
}

TEST(Keyings, AWindowKeyComesBackFromTheDatabasesTextsAndHasALabelOfItsOwn) {
  const schema::ActionContextKey k = schema::context_window(five(), 2, -1);
  ASSERT_EQ(k.earlier.size(), 1u);
  ASSERT_EQ(k.later.size(), 1u);
  EXPECT_EQ(k.before_text(), "pick-top whiteb blueb ; place-top whiteb tablel");
  EXPECT_EQ(schema::ActionContextKey::from_texts(k.before_text(), k.now.str(), k.after_text(), k.kind), k);
  const schema::ActionContextKey paper = schema::context_at(five(), 2);
  EXPECT_EQ(schema::ActionContextKey::from_texts(paper.before_text(), paper.now.str(), paper.after_text(), paper.kind), paper);
  EXPECT_EQ(paper.before_text(), paper.pre.str());
  const std::string label = schema::schema_label(k);
  EXPECT_NE(label, schema::schema_label(paper));
  EXPECT_EQ(label.rfind(schema::schema_label(paper), 0), 0u) << label;
  // a window that differs only beyond the neighbours gets another label
  auto other = k;
  other.later.front() = SymbolicAction::parse("pick-top greenb blueb");
  EXPECT_NE(schema::schema_label(other), label);
  EXPECT_THROW((void)schema::ActionContextKey::from_texts("pick-top whiteb ; pl@ce", "x", "", schema::KeyKind::Context),
               std::invalid_argument);
}

TEST(Keyings, TheLayoutKeySaysWhatStandsOnTheOtherTableParts) {
  const execution::KeyingChoice c = execution::keying_by_name("sa-layout");
  const execution::ContextKeyer keyer(stacking(), c.kind, c.keying);
  const std::vector<std::string> facts{"(in hand whiteb)", "(on tablel air)", "(on tablem blueb)", "(on blueb greenb)",
                                       "(on tabler air)"};
  // place-top names tablel: the key says what stands on the other two
  EXPECT_EQ(keyer.key_at(five(), 1, facts).lookup.str(), "- | place-top box tablel | layout tablem box tabler air");
  EXPECT_EQ(keyer.key_at(five(), 0, facts).lookup.str(),
            "- | pick-top box box | layout tablel air tablem box tabler air");
  // the same action beside another layout is another key; without facts there is none to read
  const std::vector<std::string> other{"(on tablel air)", "(on tablem air)", "(on tabler blueb)"};
  EXPECT_NE(keyer.key_at(five(), 1, other).lookup, keyer.key_at(five(), 1, facts).lookup);
  EXPECT_THROW((void)keyer.key_at(five(), 1), std::logic_error);
}

TEST(Keyings, TheRefiningKeyingStartsFromTheActionAloneWithTheLayoutAsItsFinerKey) {
  const execution::KeyingChoice c = execution::keying_by_name("sa-refine");
  EXPECT_EQ(c.kind, schema::KeyKind::SingleAction);
  const execution::ContextKeyer keyer(stacking(), c.kind, c.keying);
  const std::vector<std::string> facts{"(on tablel air)", "(on tablem blueb)", "(on tabler air)"};
  const execution::StepKey k = keyer.key_at(five(), 1, facts);
  EXPECT_EQ(k.lookup.str(), "* | place-top box tablel | *");
  ASSERT_TRUE(k.refined.has_value());
  EXPECT_EQ(k.refined->str(), "- | place-top box tablel | layout tablem box tabler air");
  // the paper's keyings have no finer key
  EXPECT_FALSE(execution::ContextKeyer(stacking(), schema::KeyKind::Context).key_at(five(), 1, facts).refined);
}

TEST(Keyings, ACommandLineKnowsEveryBuiltInNameAndNoOther) {
  for (const char* name :
       {"ac", "sa", "ac-operators", "ac-labels", "ac-classes", "ac-window-2", "ac-window-9", "ac-plan", "sa-layout", "sa-refine"}) {
    EXPECT_TRUE(execution::is_builtin_keying(name)) << name;
    EXPECT_NO_THROW((void)execution::keying_by_name(name)) << name;
  }
  for (const char* name : {"ac-window-1", "ac-window-10", "ac-window-K", "AC", ""}) {
    EXPECT_FALSE(execution::is_builtin_keying(name)) << name;
    EXPECT_THROW((void)execution::keying_by_name(name), std::invalid_argument) << name;
  }
  try {
    (void)execution::keying_by_name("ac-window");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ac-operators"), std::string::npos) << e.what();
  }
  EXPECT_EQ(execution::builtin_keying_names().size(), execution::builtin_keyings().size() - 1 + 8);
}
