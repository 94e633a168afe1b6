// Every built-in keying runs the same loop, teacher and player: a short stacking sequence taught
// from an empty database under each, its keys of the keying's form, then replayed from the file
// with the teacher off. And the shape classes the ac-classes keying names objects by, measured in
// the scenes' models.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/execution/execution_report.hpp"
#include "core/execution/keyings.hpp"
#include "sim/execution/execution_loop.hpp"
#include "sim/scenario/shape_classes.hpp"
#include "tests/scratch_path.hpp"

namespace {

using namespace octamp;

const sim::TaskScene& stacking() {
  static const sim::TaskScene scene(scenario::load_task_scenario("stacking", OCTAMP_SOURCE_DIR));
  return scene;
}

sim::LoopConfig config(const std::string& keying) {
  sim::LoopConfig c;
  execution::KeyingChoice k = execution::keying_by_name(keying);
  c.mode = k.kind;
  c.keying = std::move(k.keying);
  return c;
}

std::map<std::string, std::string> classes_of(const std::string& scenario) {
  const sim::TaskScene scene(scenario::load_scenario(std::filesystem::path(OCTAMP_SOURCE_DIR) / scenario, OCTAMP_SOURCE_DIR));
  return sim::shapeClasses(scene);
}

// what a key of each keying looks like: a property every key it stores has, or some key has
bool every_key_has_its_form(const std::string& keying, const std::string& key) {
  const std::string pre = key.substr(0, key.find(" | "));
  if (keying == "ac-operators") return pre.find(' ') == std::string::npos;  // an operator, or "-"
  if (keying == "ac-classes") return key.find("tablel") == std::string::npos && key.find("tabler") == std::string::npos;
  if (keying == "sa-layout") return key.rfind("- | ", 0) == 0 && key.find(" | layout") != std::string::npos;
  if (keying == "sa-refine") return key.rfind("* | ", 0) == 0 || key.find(" | layout") != std::string::npos;
  return true;
}
bool some_key_has_its_form(const std::string& keying, const std::string& key) {
  if (keying == "ac-labels") return key.find("whiteb") != std::string::npos || key.find("greenb") != std::string::npos;
  if (keying == "ac-classes") return key.find("tablepart") != std::string::npos && key.find("box") != std::string::npos;
  if (keying == "ac-window-2" || keying == "ac-plan") return key.find(" ; ") != std::string::npos;
  if (keying == "sa-layout") return key.find(" | layout tablel ") != std::string::npos;
  return true;
}

}  // namespace

class BuiltInKeying : public ::testing::TestWithParam<std::string> {};

TEST_P(BuiltInKeying, TeachesAShortSequenceThenReplaysItWithTheTeacherOff) {
  const std::string path = test::scratch_path("keying-" + GetParam() + ".sqlite").string();
  std::filesystem::remove(path);
  bool some = false;
  {
    schemadb::OpenOptions o;
    o.sync_to_disk = false;
    schemadb::SchemaDatabase db(path, o);
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      sim::TeachingOracle teacher(stacking(), seed);
      sim::ExecutionLoop loop(stacking(), db, &teacher, config(GetParam()));
      const auto r = loop.solve(seed);
      const std::string report = execution::to_json(r, execution::JsonTimings::Omit);
      EXPECT_TRUE(r.solved) << report;
      EXPECT_EQ(r.failures, 0) << report;
      EXPECT_EQ(r.mode, GetParam());
      for (const auto& a : r.actions) {
        EXPECT_TRUE(every_key_has_its_form(GetParam(), a.key)) << a.key;
        some = some || some_key_has_its_form(GetParam(), a.key);
      }
    }
  }
  EXPECT_TRUE(some) << GetParam() << ": no key of the keying's form";
  // a new connection, no teacher: the keying finds every motion in the file
  schemadb::SchemaDatabase db(path);
  sim::ExecutionLoop loop(stacking(), db, nullptr, config(GetParam()));
  const auto r = loop.solve(1);
  EXPECT_TRUE(r.solved) << execution::to_json(r, execution::JsonTimings::Omit);
  EXPECT_EQ(r.demonstrations, 0);
}

INSTANTIATE_TEST_SUITE_P(EveryOneBeyondThePapers, BuiltInKeying,
                         ::testing::Values("ac-operators", "ac-labels", "ac-classes", "ac-window-2", "ac-plan", "sa-layout", "sa-refine"),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           std::string n = p.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

TEST(RefiningKeying, AMotionThatFailedSplitsItsActionByTheLayoutAndTheSplitStaysInTheDatabase) {
  const std::string path = test::scratch_path("keying-refine-split.sqlite").string();
  std::filesystem::remove(path);
  std::string split;
  {
    schemadb::SchemaDatabase db(path);
    sim::TeachingOracle teacher(stacking(), 1);
    sim::ExecutionLoop loop(stacking(), db, &teacher, config("sa-refine"));
    const auto first = loop.solve(1);
    ASSERT_TRUE(first.solved) << execution::to_json(first, execution::JsonTimings::Omit);
    for (const auto& a : first.actions) EXPECT_EQ(a.key.rfind("* | ", 0), 0u) << "nothing failed yet: " << a.key;
    // the stored motion of the first action fails once (as a replay that struck would count it)
    split = first.actions.front().key;
    const auto stored = db.keys_for_action(schema::SymbolicAction::parse(split.substr(4, split.size() - 8)));
    ASSERT_FALSE(stored.empty()) << split;
    (void)db.count_failed_replay(stored.front());
    const auto again = loop.solve(1);
    ASSERT_TRUE(again.solved) << execution::to_json(again, execution::JsonTimings::Omit);
    // the same problem: its first action now takes the layout key and is taught under it
    EXPECT_NE(again.actions.front().key.find(" | layout "), std::string::npos) << again.actions.front().key;
    EXPECT_TRUE(again.actions.front().demonstrated);
    EXPECT_EQ(again.demonstrations, 1) << execution::to_json(again, execution::JsonTimings::Omit);
  }
  // a fresh process with the teacher off finds the split and the finer motion in the file
  schemadb::SchemaDatabase db(path);
  sim::ExecutionLoop loop(stacking(), db, nullptr, config("sa-refine"));
  const auto r = loop.solve(1);
  EXPECT_TRUE(r.solved) << execution::to_json(r, execution::JsonTimings::Omit);
  EXPECT_NE(r.actions.front().key.find(" | layout "), std::string::npos);
  EXPECT_EQ(r.demonstrations, 0);
}

TEST(ShapeClasses, ThingsOfOneShapeShareAClassAndTheRestKeepTheirLabels) {
  const auto pouring = classes_of("scenarios/pouring/scenario.yaml");
  // the paper's two cups are of one size; the bottle is alone
  EXPECT_EQ(pouring.at("whitec"), "cup");
  EXPECT_EQ(pouring.at("redc"), "cup");
  EXPECT_EQ(pouring.count("bottle"), 0u);
  for (const char* part : {"tablel", "tablem", "tabler"}) EXPECT_EQ(pouring.at(part), "tablepart");
  const auto stacking_classes = sim::shapeClasses(stacking());
  for (const char* box : {"whiteb", "blueb", "greenb"}) EXPECT_EQ(stacking_classes.at(box), "box");
  EXPECT_EQ(classes_of("scenarios/variants/pouring-third-cup/scenario.yaml").at("bluec"), "cup");
}

TEST(ShapeClasses, BoxesOfThreeSizesAreThreeShapes) {
  const auto unequal = classes_of("scenarios/variants/stacking-unequal-boxes/scenario.yaml");
  for (const char* box : {"whiteb", "blueb", "greenb"}) EXPECT_EQ(unequal.count(box), 0u) << box;
  EXPECT_EQ(unequal.at("tablem"), "tablepart");
  // a looser tolerance than the sizes' difference joins them: the tolerance is what decides
  const sim::TaskScene scene(scenario::load_scenario(
      std::filesystem::path(OCTAMP_SOURCE_DIR) / "scenarios/variants/stacking-unequal-boxes/scenario.yaml", OCTAMP_SOURCE_DIR));
  EXPECT_EQ(sim::shapeClasses(scene, 0.5).at("whiteb"), "box");
}
