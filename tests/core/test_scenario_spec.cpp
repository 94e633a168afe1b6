// Scenario files load, and broken ones are rejected with file, line and cause.
#include <gtest/gtest.h>

#include <algorithm>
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

const std::string kGood = R"yaml(task: stacking
scene: models/scenes/stacking.xml
domain: scenarios/stacking/domain.pddl
goal: scenarios/stacking/goal.pddl
table_parts: [tablel, tablem, tabler]
initial_states: {reachable_from: scenarios/stacking/problems/table2.pddl, keep: ["(in hand air)"]}
objects:
  - {name: whiteb, type: box, body: whiteB}
  - {name: blueb, type: box, body: blueB}
  - {name: greenb, type: box, body: greenB}
)yaml";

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
  expect_error(kGood + "colour: red\n", "unknown key 'colour' in the scenario", ":11:");
  expect_error(kGood.substr(kGood.find("scene:")), "lacks the required key 'task'");
  expect_error(kGood + "water: {container: kettle}\n", "water container 'kettle' is not one of the objects' bodies");
  expect_error(kGood + "randomisation: {settle_time: soon}\n", "'settle_time' has a value of the wrong type ('soon')");
  std::string missing = kGood;
  missing.replace(missing.find("stacking.xml"), 12, "stackin.xml");
  expect_error(missing, "does not exist", ":2:");
  std::string dup = kGood + "  - {name: whiteb, type: box, body: whiteB}\n";
  expect_error(dup, "duplicate object name 'whiteb'", ":11:");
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
  expect_error(kGood + "randomisation: {yaw_jitter_deg: -5}\n", "must be >= 0", ":11:");
  expect_error(kGood + "randomisation: {drop_height: -0.01}\n", "must be >= 0", ":11:");
  expect_error(kGood + "tolerances: {min_water_particles: 0}\n", "'min_water_particles' >= 1", ":11:");
  expect_error(kGood + "tolerances: {max_contact_gap: -0.001}\n", "must be >= 0", ":11:");
}

TEST(ScenarioSpec, TheInitialStatesComeFromTheFileAndItsErrorsNameTheLine) {
  const std::string path = test::scratch_path("scenario.yaml").string();
  std::ofstream(path) << kGood;
  EXPECT_EQ(scenario::load_scenario(path, kData).initial_states.size(), 60U);
  const auto with_states = [](const std::string& section) {
    std::string text = kGood;
    const auto at = text.find("initial_states:");
    text.replace(at, text.find('\n', at) - at, section);
    return text;
  };
  expect_error(with_states("initial_states: {keep: [\"(in hand air)\"]}"),
               "'initial_states' lacks the required key 'reachable_from'", ":6:");
  expect_error(with_states("initial_states: {reachable_from: scenarios/stacking/problems/nowhere.pddl}"), "does not exist",
               ":6:");
  expect_error(with_states("initial_states: {reachable_from: scenarios/stacking/problems/table2.pddl, keep: [\"(holding whiteb)\"]}"),
               "'keep' names the predicate 'holding', which the domain does not declare", ":6:");
  expect_error(with_states("initial_states: {reachable_from: scenarios/stacking/problems/table2.pddl, keep: [\"(on redb air)\"]}"),
               "'keep' names the object 'redb'", ":6:");
  expect_error(with_states("initial_states: {reachable_from: scenarios/stacking/problems/table2.pddl, keep: [\"in hand air\"]}"),
               "is not of the form (predicate arg ...)", ":6:");
  expect_error(with_states("initial_states: {reachable_from: scenarios/stacking/problems/table2.pddl, keep: [\"(on tablel)\"]}"),
               "'on' takes 2 arguments", ":6:");
  // both the hand empty and not: nothing is left
  expect_error(with_states("initial_states: {reachable_from: scenarios/stacking/problems/table2.pddl, keep: [\"(in hand air)\", "
                           "\"(not (in hand air))\"]}"),
               "no state reachable from the init of");
  // the pouring problem's init names objects this scenario does not have
  expect_error(with_states("initial_states: {reachable_from: scenarios/pouring/problems/table2.pddl}"),
               "'reachable_from' names a problem that does not read");
  std::string no_section = kGood;
  no_section.erase(no_section.find("initial_states:"), no_section.find("objects:") - no_section.find("initial_states:"));
  expect_error(no_section, "the scenario lacks the required key 'initial_states'");
}

TEST(ScenarioSpec, ANegatedKeepAtomLeavesOutTheStatesWhereItHolds) {
  std::string text = kGood;
  const auto at = text.find("initial_states:");
  text.replace(at, text.find('\n', at) - at,
               "initial_states: {reachable_from: scenarios/stacking/problems/table2.pddl, keep: [\"(in hand air)\", \"(not (on tablel air))\"]}");
  const std::string path = test::scratch_path("scenario.yaml").string();
  std::ofstream(path) << text;
  const auto spec = scenario::load_scenario(path, kData);
  EXPECT_EQ(spec.initial_states.size(), 36U);  // the 60 less the 24 with tablel free
  for (const auto& s : spec.initial_states) EXPECT_FALSE(s.contains("(on tablel air)"));
}

TEST(ScenarioSpec, AnOrderFileListsEveryStateOnceOrNamesTheLine) {
  const std::string order = test::scratch_path("order.txt").string();
  const std::string path = test::scratch_path("scenario.yaml").string();
  std::ifstream in(kData / "scenarios/stacking/state_order.txt");
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);)
    if (!l.empty() && l[0] != '#') lines.push_back(l);
  ASSERT_EQ(lines.size(), 60U);
  std::string text = kGood;
  text.replace(text.find("keep:"), 5, "order: " + order + ", keep:");
  const auto load_with = [&](const std::vector<std::string>& listed) {
    std::ofstream out(order);
    out << "# a comment\n\n";
    for (const auto& l : listed) out << l << "\n";
    out.close();
    std::ofstream(path) << text;
    return scenario::load_scenario(path, kData);
  };
  // reversed, with the atoms of the first line shuffled and spaced: read as listed
  auto reversed = lines;
  std::reverse(reversed.begin(), reversed.end());
  const std::string first = reversed.front();
  const auto cut = first.find(") (");
  reversed.front() = first.substr(cut + 2) + "   " + first.substr(0, cut + 1);
  const auto spec = load_with(reversed);
  ASSERT_EQ(spec.initial_states.size(), 60U);
  const auto listed = scenario::load_task_scenario("stacking", kData).initial_states;
  EXPECT_EQ(spec.initial_states.front(), listed.back());
  EXPECT_EQ(spec.initial_states.back(), listed.front());
  const auto expect_order_error = [&](const std::vector<std::string>& bad, const std::string& cause) {
    try {
      (void)load_with(bad);
      FAIL() << "expected '" << cause << "'";
    } catch (const scenario::ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find(cause), std::string::npos) << e.what();
    }
  };
  auto twice = lines;
  twice[5] = twice[2];
  expect_order_error(twice, order + ":8: error: the same state as line 5");
  auto short_list = lines;
  short_list.pop_back();
  expect_order_error(short_list, "lists 59 of the 60 initial states; the first missing: (in hand air)");
  auto foreign = lines;
  foreign[0] = "(in hand air) (on tablel air)";
  expect_order_error(foreign, order + ":3: error: this is not one of the 60 initial states");
  auto garbled = lines;
  garbled[1] = "in hand air";
  expect_order_error(garbled, order + ":4: error: not a list of atoms");
}

TEST(ScenarioSpec, TheTeachersSkillsAreDeclaredPerOperator) {
  const auto p = scenario::load_task_scenario("pouring", kData);
  ASSERT_NE(p.skill_for("cover"), nullptr);
  EXPECT_EQ(p.skill_for("cover")->skill, "set-down-from-above");
  EXPECT_EQ(p.skill_for("cover")->rest, "over-neck");
  EXPECT_EQ(p.skill_for("pour")->object, 2);
  EXPECT_EQ(p.skill_for("pour")->target, 1);
  EXPECT_FALSE(p.skill_for("place-side-inverted")->upright);
  EXPECT_EQ(p.skill_for("juggle"), nullptr);
  expect_error(kGood + "teacher:\n  pick-up: {skill: grasp-from-above}\n", "'teacher' names 'pick-up', which the domain", ":12:");
  expect_error(kGood + "teacher:\n  pick-top: {skill: grasp-from-above, object: 3}\n", "fewer than its skill's 'object' or 'target'", ":12:");
  expect_error(kGood + "teacher:\n  pick-top: {skill: grasp-from-above}\n  pick-top: {skill: pour}\n", "declared twice", ":13:");
  expect_error(kGood + "teacher:\n  pick-top: {object: 1}\n", "lacks the required key 'skill'", ":12:");
  expect_error(kGood + "teacher:\n  pick-top: {skill: grasp-from-above, hand: left}\n", "unknown key 'hand'", ":12:");
}
