// Scenario files load, and broken ones are rejected with file, line and cause.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "core/scenario/scenario_spec.hpp"
#include "tests/scratch_path.hpp"

using namespace octamp;

namespace {

const std::filesystem::path kData = OCTAMP_SOURCE_DIR;

/// Writes `text` to a temporary scenario file and loads it, expecting an error with `cause`.
void expect_error(const std::string& text, const std::string& cause, const std::string& location = "") {
  const std::string path = test::scratch_path("scenario.yaml").string();
  std::ofstream(path) << text;
  try {
    (void)scenario::load_scenario(path, kData);
    FAIL() << "expected a ScenarioError containing '" << cause << "'";
  } catch (const scenario::ScenarioError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(cause), std::string::npos) << m;
    EXPECT_NE(m.find(path + location), std::string::npos) << m;
  }
}

const std::string kGood = R"(task: stacking
scene: models/scenes/stacking.xml
domain: scenarios/stacking/domain.pddl
goal: scenarios/stacking/goal.pddl
table_parts: [tablel, tablem, tabler]
objects:
  - {name: whiteb, type: box, body: whiteB}
  - {name: blueb, type: box, body: blueB}
  - {name: greenb, type: box, body: greenB}
)";

}  // namespace

TEST(ScenarioSpec, LoadsBothTasks) {
  const auto s = scenario::load_task_scenario("stacking", kData);
  EXPECT_EQ(s.task, "stacking");
  EXPECT_EQ(s.objects.size(), 3U);
  EXPECT_EQ(s.object("whiteb").body, "whiteB");
  EXPECT_FALSE(s.vocabulary.lateral);
  const auto p = scenario::load_task_scenario("pouring", kData);
  EXPECT_TRUE(p.object("redc").holds_objects);
  EXPECT_FALSE(p.object("bottle").holds_objects);
  EXPECT_EQ(p.water_container, "bottle");
  EXPECT_TRUE(p.vocabulary.lateral);
  EXPECT_DOUBLE_EQ(p.randomisation.settle_time, 1.5);
  EXPECT_THROW((void)p.object("teapot"), scenario::ScenarioError);
}

TEST(ScenarioSpec, RejectsBrokenFiles) {
  expect_error("task: [stacking\n", "error", ":");
  expect_error(kGood + "colour: red\n", "unknown key 'colour' in the scenario", ":10:");
  expect_error(kGood.substr(kGood.find("scene:")), "lacks the required key 'task'");
  expect_error(kGood + "water: {container: kettle}\n", "water container 'kettle' is not one of the objects' bodies");
  expect_error(kGood + "randomisation: {settle_time: soon}\n", "'settle_time' has a value of the wrong type ('soon')");
  std::string missing = kGood;
  missing.replace(missing.find("stacking.xml"), 12, "stackin.xml");
  expect_error(missing, "does not exist", ":2:");
  std::string dup = kGood + "  - {name: whiteb, type: box, body: whiteB}\n";
  expect_error(dup, "duplicate object name 'whiteb'", ":10:");
  std::string no_green = kGood.substr(0, kGood.find("  - {name: greenb"));
  expect_error(no_green, "unknown object 'greenb'");
  std::string bad_type = kGood;
  bad_type.replace(bad_type.find("type: box, body: blueB"), 9, "type: cup");
  expect_error(bad_type, "unknown type 'cup'");
}

TEST(ScenarioSpec, ProblemTextParsesWithTheGoal) {
  const auto s = scenario::load_task_scenario("stacking", kData);
  const std::string text = scenario::problem_text(s, {"(in hand air)", "(on tablel air)"}, "p1");
  EXPECT_NE(text.find("(:objects whiteb - box blueb - box greenb - box tablel - tablepart"), std::string::npos) << text;
  EXPECT_NE(text.find("(:goal"), std::string::npos);
}

TEST(ScenarioSpec, GoalErrorsPointIntoTheGoalFile) {
  // The goal is checked inside a generated problem; its errors used to carry that problem's
  // line numbers (4 lines off) under the goal file's name.
  const std::string goal = test::scratch_path("goal.pddl").string();
  std::ofstream(goal) << "; a comment line\n(:goal (and (on tablem whiteb)\n            (on whiteb ghost)))\n";
  std::string text = kGood;
  text.replace(text.find("scenarios/stacking/goal.pddl"), 28, goal);
  const std::string path = test::scratch_path("scenario.yaml").string();
  std::ofstream(path) << text;
  try {
    (void)scenario::load_scenario(path, kData);
    FAIL() << "expected a ScenarioError";
  } catch (const scenario::ScenarioError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(goal + ":3:14: error: unknown object 'ghost'"), std::string::npos) << m;
  }
}

TEST(ScenarioSpec, KeepsTheDomainsWarningsForTheCommandsToShow) {
  const std::string path = test::scratch_path("scenario.yaml").string();
  std::ofstream(path) << kGood;
  EXPECT_TRUE(scenario::load_scenario(path, kData).pddl_warnings.empty()) << "the project's domain declares what it uses";
  // the same domain without ':equality' declared is read, with one warning naming the file
  std::ifstream in(kData / "scenarios/stacking/domain.pddl");
  std::string domain((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  domain.replace(domain.find(" :equality"), 10, "");
  const std::string own = test::scratch_path("own-domain.pddl").string();
  std::ofstream(own) << domain;
  std::string text = kGood;
  text.replace(text.find("scenarios/stacking/domain.pddl"), 30, own);
  std::ofstream(path) << text;
  const auto spec = scenario::load_scenario(path, kData);
  ASSERT_EQ(spec.pddl_warnings.size(), 1U);
  EXPECT_EQ(spec.pddl_warnings[0].rfind(own + ":", 0), 0U) << spec.pddl_warnings[0];
  EXPECT_NE(spec.pddl_warnings[0].find("without declaring :equality"), std::string::npos) << spec.pddl_warnings[0];
}

TEST(ScenarioSpec, RejectsNegativeRandomisationAndTolerances) {
  // A negative yaw jitter or drop height, or min_water_particles of 0 (water read in every
  // cup), used to load silently.
  expect_error(kGood + "randomisation: {yaw_jitter_deg: -5}\n", "must be >= 0", ":10:");
  expect_error(kGood + "randomisation: {drop_height: -0.01}\n", "must be >= 0", ":10:");
  expect_error(kGood + "tolerances: {min_water_particles: 0}\n", "'min_water_particles' >= 1", ":10:");
  expect_error(kGood + "tolerances: {max_contact_gap: -0.001}\n", "must be >= 0", ":10:");
}
