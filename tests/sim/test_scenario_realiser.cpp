// Scene -> predicates: random physical scenarios settle into the intended symbolic state and
// the planner solves them; hand-built scenes show every relation; the reading is robust to
// jitter; realisation is deterministic.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <numbers>

#include "core/pddl/parser.hpp"
#include "core/planning/planner.hpp"
#include "core/statespace/initial_states.hpp"
#include "sim/control/robot.hpp"
#include "sim/control/scripted.hpp"
#include "sim/scenario/scenario_realiser.hpp"
#include "sim/scenario/task_scene.hpp"
#include "tests/scenario_files.hpp"

using namespace octamp;

namespace {

const std::filesystem::path kData = OCTAMP_SOURCE_DIR;

bool has(const std::vector<std::string>& facts, const std::string& f) {
  return std::find(facts.begin(), facts.end(), f) != facts.end();
}

std::string diff(const sim::RealisedState& r) {
  std::string s;
  for (const auto& f : r.intended)
    if (!has(r.observed, f)) s += " missing " + f;
  for (const auto& f : r.observed)
    if (!has(r.intended, f)) s += " extra " + f;
  return s;
}

/// An enumerated initial state of `task` that holds all `atoms` (empty when none does).
statespace::SymbolicState state_with(const std::string& task, std::initializer_list<const char*> atoms) {
  for (const auto& s : scenario::load_task_scenario(task, OCTAMP_SOURCE_DIR).initial_states)
    if (std::all_of(atoms.begin(), atoms.end(), [&](const char* a) { return s.contains(a); })) return s;
  return {};
}

class RandomScenarios : public ::testing::TestWithParam<std::string> {};

}  // namespace

// The two tasks on 200 seeds; each variant on 25 in CI and on 200 with OCTAMP_SCENE_SEEDS=200
// (scripts/variant_table.sh runs that).
int seedsFor(const std::string& scenario_file) {
  if (scenario_file.find("scenarios/variants/") == std::string::npos) return 200;
  const char* env = std::getenv("OCTAMP_SCENE_SEEDS");
  return env != nullptr ? std::max(1, std::atoi(env)) : 25;
}

TEST_P(RandomScenarios, SeededScenesSettleIntoTheIntendedStateAndArePlannable) {
  const std::string task = GetParam();
  const sim::TaskScene scene(scenario::load_scenario(kData / task, kData));
  sim::World world(scene.model());
  const sim::ScenarioRealiser realiser(scene);
  const auto& states = scene.spec().initial_states;
  const auto domain = pddl::load_domain(scene.spec().domain.string());
  int matched = 0;
  const int seeds = seedsFor(task);
  for (std::uint64_t seed = 0; seed < static_cast<std::uint64_t>(seeds); ++seed) {
    const auto r = realiser.realise(world, statespace::draw_state(states, seed), seed);
    EXPECT_TRUE(r.matches()) << task << " seed " << seed << ":" << diff(r);
    matched += r.matches();
    const std::string name = scene.spec().task + "-" + std::to_string(seed);
    const auto problem = pddl::parse_problem(scenario::problem_text(scene.spec(), r.observed, name), name, domain);
    const auto o = planning::plan_problem(domain, problem, {});
    EXPECT_EQ(o.status, planning::SearchStatus::Solved) << name;
  }
  RecordProperty("matched", matched);
  RecordProperty("seeds", seeds);
}

// the two tasks and every variant
std::vector<std::string> everyScenario() {
  std::vector<std::string> files = {"scenarios/stacking/scenario.yaml", "scenarios/pouring/scenario.yaml"};
  const auto variants = test::variant_scenarios();
  files.insert(files.end(), variants.begin(), variants.end());
  return files;
}

INSTANTIATE_TEST_SUITE_P(Scenarios, RandomScenarios, ::testing::ValuesIn(everyScenario()), test::scenario_test_name);

TEST(ScenarioRealiser, IsDeterministicAndJitterDoesNotChangeTheFacts) {
  const sim::TaskScene scene(scenario::load_task_scenario("stacking", kData));
  sim::World a(scene.model()), b(scene.model());
  const sim::ScenarioRealiser realiser(scene);
  const auto state = scenario::load_task_scenario("stacking", OCTAMP_SOURCE_DIR).initial_states.front();
  const auto ra = realiser.realise(a, state, 11);
  const auto rb = realiser.realise(b, state, 11);
  ASSERT_EQ(a.rawModel()->nq, b.rawModel()->nq);
  EXPECT_EQ(std::memcmp(a.raw()->qpos, b.raw()->qpos, sizeof(double) * static_cast<std::size_t>(a.rawModel()->nq)), 0);
  // other seeds jitter position by up to 1 cm and yaw by up to 15 degrees: same facts
  for (std::uint64_t seed : {1U, 2U, 3U, 4U, 5U}) {
    const auto r = realiser.realise(b, state, seed);
    EXPECT_EQ(r.observed, ra.observed) << "seed " << seed;
  }
  const Eigen::Vector3d moved = b.bodyPose("whiteB").position - a.bodyPose("whiteB").position;  // not auto: an Eigen expression would dangle
  EXPECT_GT(moved.head<2>().norm(), 1e-4);  // the jitter really moved the boxes
}

TEST(ScenarioRealiser, JitterAtTheCornersOfItsRangeDoesNotChangeTheFacts) {
  // every object at +-1 cm in x and y and +-15 degrees of yaw at once (the scenarios' ranges),
  // all the same way or alternating from object to object (a stacked box then sits 30 degrees
  // turned and shifted against the one below): stacks of boxes, cups both ways up, the covered
  // bottle and nested cups still read as the intended state
  struct Case {
    const char* task;
    std::vector<std::string> atoms;  // not an initializer_list: its array would not outlive `cases`
  };
  const std::vector<Case> cases{
      {"stacking", {"(on whiteb blueb)", "(on blueb greenb)"}},  // a tower of three
      {"stacking", {"(on tablel whiteb)", "(on tablem blueb)", "(on tabler greenb)"}},
      {"pouring", {"(in redc bottle)", "(under whitec tablem)"}},  // covered bottle, upright cup
      {"pouring", {"(on whitec tablel)", "(on redc tabler)"}},     // both cups upside down
      {"pouring", {"(on redc whitec)"}},                            // nested
  };
  for (const Case& c : cases) {
    const sim::TaskScene scene(scenario::load_task_scenario(c.task, kData));
    sim::World world(scene.model());
    const sim::ScenarioRealiser realiser(scene);
    statespace::SymbolicState state;
    for (const auto& s : scenario::load_task_scenario(c.task, OCTAMP_SOURCE_DIR).initial_states)
      if (std::all_of(c.atoms.begin(), c.atoms.end(), [&](const std::string& a) { return s.contains(a); })) state = s;
    ASSERT_FALSE(state.atoms.empty()) << c.task << ": no enumerated state has the atoms";
    for (const double x : {-1.0, 1.0}) {
      for (const double y : {-1.0, 1.0}) {
        for (const double yaw : {-1.0, 1.0}) {
          for (const bool alternate : {false, true}) {
            const auto r = realiser.realise(world, state, sim::FixedJitter{x, y, yaw, alternate});
            EXPECT_TRUE(r.matches()) << c.task << " jitter (" << x << ", " << y << ", " << yaw << ")"
                                     << (alternate ? " alternating" : "") << ":" << diff(r);
          }
        }
      }
    }
  }
  const sim::TaskScene scene(scenario::load_task_scenario("stacking", kData));
  sim::World world(scene.model());
  EXPECT_THROW((void)sim::ScenarioRealiser(scene).realise(world, scenario::load_task_scenario("stacking", OCTAMP_SOURCE_DIR).initial_states.front(),
                                                          sim::FixedJitter{1.5, 0.0, 0.0}),
               scenario::ScenarioError);
}

TEST(ScenarioRealiser, WaterInACupAndCupsBothWaysUp) {
  const sim::TaskScene scene(scenario::load_task_scenario("pouring", kData));
  sim::World world(scene.model());
  const sim::ScenarioRealiser realiser(scene);
  // bottle on tablel uncovered, whitec upright on tablem, redc upside down on tabler
  const auto state = state_with("pouring", {"(under bottle tablel)", "(under whitec tablem)", "(on redc tabler)"});
  ASSERT_FALSE(state.atoms.empty());
  const auto r = realiser.realise(world, state, 3);
  EXPECT_TRUE(r.matches()) << diff(r);
  EXPECT_TRUE(has(r.observed, "(in bottle water)"));
  EXPECT_FALSE(has(r.observed, "(in whitec water)"));
  // pour the beads into the upright cup by hand: the reader must see water in it
  scene.water().fill(world, "whiteC");
  sim::Robot robot(scene.model());
  robot.arm().holdCurrent(world);
  robot.wait(world, 1.0);
  const auto f = scene.readFacts(world);
  EXPECT_TRUE(has(f, "(in whitec water)"));
  EXPECT_FALSE(has(f, "(in bottle water)"));
  EXPECT_TRUE(has(f, "(under whitec tablem)"));
  EXPECT_TRUE(has(f, "(on redc tabler)"));
  EXPECT_TRUE(has(f, "(under redc air)"));
}

TEST(ScenarioRealiser, HeldBoxRelatesToTheHandFromItsTop) {
  const sim::TaskScene scene(scenario::load_task_scenario("stacking", kData));
  sim::World world(scene.model());
  // every box alone on a part
  const auto state = state_with("stacking", {"(under whiteb tablel)", "(under blueb tablem)", "(under greenb tabler)"});
  ASSERT_FALSE(state.atoms.empty());
  ASSERT_TRUE(sim::ScenarioRealiser(scene).realise(world, state, 0).matches());
  sim::Robot robot(scene.model());
  robot.arm().holdCurrent(world);
  const auto picked = sim::pickFromTop(world, robot, "whiteB");
  ASSERT_TRUE(picked.ok) << picked.failure;
  const auto f = scene.readFacts(world);
  EXPECT_TRUE(has(f, "(in hand whiteb)"));
  EXPECT_TRUE(has(f, "(on whiteb hand)"));
  EXPECT_TRUE(has(f, "(under whiteb air)"));
  EXPECT_TRUE(has(f, "(on tablel air)"));
  EXPECT_FALSE(has(f, "(in hand air)"));
}

TEST(TaskScene, ReportsScenarioBodiesMissingFromTheScene) {
  auto spec = scenario::load_task_scenario("stacking", kData);
  spec.objects[0].body = "purpleB";
  try {
    const sim::TaskScene scene(std::move(spec));
    FAIL() << "expected a ScenarioError";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("'purpleB' is not in the scene"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("scenario.yaml"), std::string::npos) << e.what();
  }
}

TEST(ScenarioRealiser, BottleHeldByItsSideRelatesToTheHandLaterally) {
  const sim::TaskScene scene(scenario::load_task_scenario("pouring", kData));
  sim::World world(scene.model());
  const auto state =
      state_with("pouring", {"(under bottle tablel)", "(on bottle air)", "(under whitec tablem)", "(under redc tabler)"});
  ASSERT_FALSE(state.atoms.empty());
  ASSERT_TRUE(sim::ScenarioRealiser(scene).realise(world, state, 0).matches());
  sim::Robot robot(scene.model());
  robot.arm().holdCurrent(world);
  // the bottle stands on the outer part: approach diagonally from outside the cell (+y), where
  // no neighbour blocks the corridor
  const auto picked = sim::pickFromSide(world, robot, "bottle", -std::numbers::pi / 3.0, 0.10);
  ASSERT_TRUE(picked.ok) << picked.failure;
  const auto f = scene.readFacts(world);
  EXPECT_TRUE(has(f, "(in hand bottle)"));
  EXPECT_TRUE(has(f, "(side bottle hand)"));
  EXPECT_TRUE(has(f, "(under bottle air)"));
  EXPECT_TRUE(has(f, "(on tablel air)"));
  EXPECT_TRUE(has(f, "(in bottle water)"));
}

TEST(ScenarioRealiser, NestedUpsideDownCupsAreRealisedAndRead) {
  // what stack-cup leaves (and, since the nested states were added, an enumerated state too)
  const sim::TaskScene scene(scenario::load_task_scenario("pouring", kData));
  sim::World world(scene.model());
  statespace::SymbolicState state{{"(in bottle water)", "(in hand air)", "(on bottle air)", "(on redc whitec)",
                                   "(on tablel bottle)", "(on tablem whitec)", "(on tabler air)", "(on whitec tablem)",
                                   "(side bottle air)", "(side redc air)", "(side whitec air)", "(under bottle tablel)",
                                   "(under redc air)", "(under whitec redc)"}};
  std::sort(state.atoms.begin(), state.atoms.end());
  const auto r = sim::ScenarioRealiser(scene).realise(world, state, 4);
  EXPECT_TRUE(r.matches()) << diff(r);
}

TEST(TaskScene, EverySideOfABoxInTheRealScene) {
  // the stacking scene read with the lateral relation on, boxes placed by hand
  auto spec = scenario::load_task_scenario("stacking", kData);
  spec.vocabulary.lateral = true;
  const sim::TaskScene scene(std::move(spec));
  sim::World world(scene.model());
  const double top = scene.partTop("tablem");
  const Eigen::Vector2d c = scene.partRegion("tablem").region.center();
  constexpr double kHalf = 0.025, kGap = 0.0001;  // 0.1 mm above supports: MuJoCo 2.2's box-box quirk
  // whiteB lying on its side on tablem; blueB standing against it; greenB on tabler
  const Eigen::Quaterniond on_side(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()));
  world.setBodyPose("whiteB", {Eigen::Vector3d(c.x(), c.y(), top + kHalf + kGap), on_side});
  world.setBodyPose("blueB", {Eigen::Vector3d(c.x() + 2 * kHalf + 0.0002, c.y(), top + kHalf + kGap),
                              Eigen::Quaterniond::Identity()});
  const Eigen::Vector2d r = scene.partRegion("tabler").region.center();
  world.setBodyPose("greenB", {Eigen::Vector3d(r.x(), r.y(), top + kHalf + kGap), Eigen::Quaterniond::Identity()});
  sim::Robot robot(scene.model());
  robot.arm().holdCurrent(world);
  // nudge blueB against whiteB, then let both rest
  robot.wait(world, 0.2);
  world.setBodyPose("blueB", {world.bodyPose("blueB").position - Eigen::Vector3d(0.0003, 0, 0), world.bodyPose("blueB").orientation});
  robot.wait(world, 0.5);
  const auto f = scene.readFacts(world);
  std::string all;
  for (const auto& x : f) all += x + " ";
  EXPECT_TRUE(has(f, "(side whiteb tablem)")) << all;  // its lateral side rests on the part
  EXPECT_TRUE(has(f, "(on whiteb air)")) << all;
  EXPECT_TRUE(has(f, "(under whiteb air)")) << all;
  EXPECT_TRUE(has(f, "(on tablem whiteb)")) << all;
  EXPECT_TRUE(has(f, "(side blueb whiteb)")) << all;  // touching side by side
  EXPECT_TRUE(has(f, "(under blueb tablem)")) << all;
  EXPECT_TRUE(has(f, "(side greenb air)")) << all;
  EXPECT_TRUE(has(f, "(on tablel air)")) << all;
}
