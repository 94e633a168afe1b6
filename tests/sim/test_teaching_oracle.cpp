// The teacher's variation belongs to the request, not to the teacher's history: a learner that
// asked for more demonstrations before (SA vs AC) must not make the teacher move differently.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <utility>

#include "core/execution/task_planner.hpp"
#include "core/statespace/initial_states.hpp"
#include "sim/scenario/scenario_realiser.hpp"
#include "sim/teaching/teaching_oracle.hpp"
#include "sim/world/world.hpp"
#include "tests/scratch_path.hpp"

namespace {

using namespace octamp;

const sim::TaskScene& stacking() {
  static const sim::TaskScene scene(scenario::load_task_scenario("stacking", OCTAMP_SOURCE_DIR));
  return scene;
}

struct Taught {
  bool completed = false;
  std::vector<double> qpos;  // the whole scene after the demonstration: arm, fingers, boxes
};

// Realises seed `problem` in a fresh world and has `teacher` perform the plan's first action.
Taught demonstrateFirstAction(sim::TeachingOracle& teacher, std::uint64_t problem) {
  const auto states = scenario::load_task_scenario("stacking", OCTAMP_SOURCE_DIR).initial_states;
  sim::World world(stacking().model());
  const auto realised = sim::ScenarioRealiser(stacking()).realise(world, statespace::draw_state(states, problem), problem);
  const auto plan = execution::TaskPlanner(stacking().spec()).plan(realised.observed);
  EXPECT_FALSE(plan.plan.empty());
  sim::Robot robot(stacking().model());
  const sim::TeachingRequest request{{}, plan.plan.at(0), plan.plan.size() > 1 ? plan.plan[1] : schema::SymbolicAction{}};
  Taught t;
  t.completed = teacher.demonstrate(world, robot, request).completed;
  const mjData* d = world.raw();
  t.qpos.assign(d->qpos, d->qpos + world.rawModel()->nq);
  return t;
}

}  // namespace

TEST(TeachingOracle, TheSameRequestGivesTheSameMotionWhateverWasAskedBefore) {
  sim::TeachingOracle busy(stacking(), 77);
  const Taught first = demonstrateFirstAction(busy, 3);
  const Taught again = demonstrateFirstAction(busy, 3);  // a second demonstration, same request
  sim::TeachingOracle fresh(stacking(), 77);
  const Taught only = demonstrateFirstAction(fresh, 3);
  ASSERT_TRUE(first.completed && again.completed && only.completed);
  EXPECT_EQ(again.qpos, only.qpos);
  EXPECT_EQ(first.qpos, only.qpos);
}

TEST(TeachingOracle, AnotherTeacherSeedVariesTheMotion) {
  sim::TeachingOracle a(stacking(), 77);
  sim::TeachingOracle b(stacking(), 78);
  const Taught ta = demonstrateFirstAction(a, 3);
  const Taught tb = demonstrateFirstAction(b, 3);
  ASSERT_TRUE(ta.completed && tb.completed);
  double largest = 0.0;
  for (std::size_t i = 0; i < ta.qpos.size(); ++i) largest = std::max(largest, std::abs(ta.qpos[i] - tb.qpos[i]));
  EXPECT_GT(largest, 1e-4) << "the teacher's seeded variation should move the arm differently";
}

// A cup set down upside down from the robot's side leaves the wrist wound up by its half turn
// in the hand; the open hand turns down again over the part only by the controller's joint-space
// detour, a long swing high over the robot. Pouring seed 8111981907394064: the teacher's
// `place-side-inverted redc tablem` was still on that swing after the usual 8 s ("clear: timed
// out") and the action failed with the cup where the plan wanted it.
namespace {

const sim::TaskScene& pouring() {
  static const sim::TaskScene scene(scenario::load_task_scenario("pouring", OCTAMP_SOURCE_DIR));
  return scene;
}

// Realises pouring seed `problem` and has the teacher perform the plan's first `steps` actions
// in order, as the loop would ask for them on an empty database.
struct TaughtPouring {
  sim::World world{pouring().model()};
  sim::Robot robot{pouring().model()};
  std::vector<schema::SymbolicAction> plan;
};

void teachFirstSteps(TaughtPouring& run, std::uint64_t problem, std::size_t steps) {
  const auto states = scenario::load_task_scenario("pouring", OCTAMP_SOURCE_DIR).initial_states;
  const auto realised = sim::ScenarioRealiser(pouring()).realise(run.world, statespace::draw_state(states, problem), problem);
  run.plan = execution::TaskPlanner(pouring().spec()).plan(realised.observed).plan;
  ASSERT_GT(run.plan.size(), steps);
  sim::TeachingOracle teacher(pouring(), problem);
  for (std::size_t t = 0; t < steps; ++t) {
    const sim::TeachingRequest request{t > 0 ? run.plan[t - 1] : schema::SymbolicAction{}, run.plan[t], run.plan[t + 1]};
    const sim::TeacherOutcome taught = teacher.demonstrate(run.world, run.robot, request);
    ASSERT_TRUE(taught.completed) << run.plan[t].str() << ": " << taught.failure;
  }
}

bool holds(const std::vector<std::string>& facts, const std::string& fact) {
  return std::find(facts.begin(), facts.end(), fact) != facts.end();
}

}  // namespace

TEST(TeachingOracle, AHandWoundUpByAHalfTurnIsGivenTimeToTurnDownAfterLettingGo) {
  TaughtPouring run;
  teachFirstSteps(run, 8111981907394064ULL, 2);
  ASSERT_EQ(run.plan[1].str(), "place-side-inverted redc tablem");
  // the hand ends facing down, as the teacher's clearing move intends
  const Eigen::Vector3d tool = run.robot.arm().tcpPose(run.world).orientation * Eigen::Vector3d::UnitZ();
  EXPECT_LT(tool.z(), -0.95);
}

// Pouring seed 6246602021646768: the red cup is taken from the right part facing the left one
// and set down there upside down, with the covered bottle standing on the middle part. Set down
// facing on, the wrist (18 cm behind the pads, at their height) came down onto the stack and
// swept bottle and white cup off the table; the hand now turns on the way until nothing stands
// behind it.
TEST(TeachingOracle, ASidePlacementTurnsTheHandSoTheWristMissesWhatStandsBesideThePart) {
  TaughtPouring run;
  teachFirstSteps(run, 6246602021646768ULL, 2);
  ASSERT_EQ(run.plan[1].str(), "place-side-inverted redc tablel");
  const sim::TaskScene& scene = pouring();
  const auto facts = scene.readFacts(run.world);
  EXPECT_TRUE(holds(facts, "(on redc tablel)") && holds(facts, "(on tablel redc)")) << "the red cup is not upside down on the left part";
  EXPECT_TRUE(holds(facts, "(under bottle tablem)")) << "the bottle was knocked off its part";
  EXPECT_TRUE(holds(facts, "(on bottle whitec)")) << "the white cup was knocked off the bottle";
}

// Pouring seed 3961230578085038: the white cup on the middle part, the red cup just set down on
// the left part, the bottle on the right: the cup is taken from the robot's side. The hand came
// over the cup facing down with the yaw it brought along and turned level on the way down by the
// shortest turn, which swept the tool axis sideways: the wrist, 18 cm behind the pads, passed
// 5 cm from the bottle's axis a few centimetres over its top, and a replay a little lower swept
// the bottle off the table. Turned level by a pitch across the approach only, the wrist stays in
// the corridor.
TEST(TeachingOracle, ASidePickFromTheRobotsSideTurnsTheHandLevelWithoutSwingingTheWristOverANeighbour) {
  TaughtPouring run;
  teachFirstSteps(run, 3961230578085038ULL, 2);
  ASSERT_EQ(run.plan[2].str(), "pick-side-inverted whitec tablem");
  const sim::TaskScene& scene = pouring();
  const int bottle = scene.objectBody("bottle");
  const double bottle_top = run.world.worldBoundingBox(bottle).max().z();
  double nearest = 1.0;  // the wrist's horizontal distance from the bottle's axis, within 15 cm over its top
  run.robot.setObserver([&](const sim::World& w) {
    const Pose tcp = run.robot.arm().tcpPose(w);
    const Eigen::Vector3d wrist = tcp.position - 0.18 * (tcp.orientation * Eigen::Vector3d::UnitZ());
    if (wrist.z() < bottle_top + 0.15)
      nearest = std::min(nearest, (wrist.head<2>() - w.bodyPose(bottle).position.head<2>()).norm());
  });
  sim::TeachingOracle teacher(pouring(), 3961230578085038ULL);
  const sim::TeachingRequest request{run.plan[1], run.plan[2], run.plan[3]};
  const sim::TeacherOutcome taught = teacher.demonstrate(run.world, run.robot, request);
  run.robot.setObserver({});
  ASSERT_TRUE(taught.completed) << taught.failure;
  // the wrist's sphere (5.5 cm) and the bottle's body (4 cm) with 3 cm to spare
  EXPECT_GT(nearest, 0.125) << "the wrist swung over the bottle";
  EXPECT_TRUE(holds(scene.readFacts(run.world), "(under bottle tabler)"));
}

// Pouring seed 8713827033842128: the bottle is taken from the right part with the fingers the
// other way up (the tool's x pointing down), then poured into the white cup on the middle part.
// The pour's tilt was signed for a tool x pointing up, so it swung the mouth away from the cup
// and the hand was sent to beyond the cup: the upright bottle came down onto it ("pour transfer:
// blocked"). The tilt now swings the mouth towards the cup whichever way up the fingers are.
TEST(TeachingOracle, APourTiltsTheMouthTowardsTheCupWhicheverWayUpTheFingersHoldTheBottle) {
  TaughtPouring run;
  teachFirstSteps(run, 8713827033842128ULL, 6);
  ASSERT_EQ(run.plan[5].str(), "pour whitec bottle tablem");
  const Eigen::Vector3d tool_x = run.robot.arm().tcpPose(run.world).orientation * Eigen::Vector3d::UnitX();
  EXPECT_LT(tool_x.z(), -0.9) << "the bottle was expected held with the fingers the other way up";
  const auto facts = pouring().readFacts(run.world);
  EXPECT_TRUE(holds(facts, "(in whitec water)"));
  EXPECT_TRUE(holds(facts, "(under whitec tablem)")) << "the white cup was knocked off its part";
}

// Pouring seed 2412787484419032: the white cup is turned upright in the hand and set down on the
// middle part with the bottle standing on the right one. Both usual ways off the cup, rising off
// it while turning the hand down and backing off along the approach, swept the bottle off the
// table with the wrist, and the rehearsal that should have shown it only asked whether the hand
// got there. Rehearsed ways now count only when they leave the rest of the scene standing, and
// the hand that has neither rises level until the wrist is over everything before it turns down.
TEST(TeachingOracle, AWayThatWouldSweepANeighbourOffTheTableIsNotTheOneTaken) {
  TaughtPouring run;
  teachFirstSteps(run, 2412787484419032ULL, 6);
  ASSERT_EQ(run.plan[5].str(), "place-side whitec tablem");
  const auto facts = pouring().readFacts(run.world);
  EXPECT_TRUE(holds(facts, "(under bottle tabler)")) << "the bottle was knocked off its part";
  EXPECT_TRUE(holds(facts, "(under whitec tablem)") && holds(facts, "(side whitec air)"))
      << "the white cup is not upright on the middle part";
}

// Pouring seed 3309281573415049: the bottle is taken from the right part for the white cup on
// the left one, with the red cup upside down on the middle part between them. Carried over as
// it was taken (the hand pointing 60 degrees left), the hand came to the cup with the wrist so
// near the shoulder that the elbow ran out ("carry over: not reachable (A4 at -2.064 of -2.094
// rad)") in every way the teacher had; turned towards the cup on the way, the pour goes over
// the red cup and gets the water in.
TEST(TeachingOracle, APourAcrossTheMiddlePartTurnsTheHandTowardsTheCup) {
  TaughtPouring run;
  teachFirstSteps(run, 3309281573415049ULL, 10);
  ASSERT_EQ(run.plan[9].str(), "pour whitec bottle tablel");
  const sim::TaskScene& scene = pouring();
  const auto facts = scene.readFacts(run.world);
  EXPECT_TRUE(holds(facts, "(in whitec water)"));
  EXPECT_GE(scene.water().countInside(run.world, scene.spec().object("whitec").body), 20) << "most of the water missed";
  EXPECT_TRUE(holds(facts, "(under redc tablem)") || holds(facts, "(on redc tablem)")) << "the red cup was knocked off the middle part";
}

// Pouring seed 2927809976218278: after such a pour, turned 30 degrees towards the cup, the bottle
// goes back to the right part. Carried back with the heading the pour left it, the hand would
// come to the part pointing along the table, where A6 runs out on the transfer ("not reachable
// (A6 at 1.715 of 1.745 rad)"); the heading is kept only where it goes, and turned where not.
TEST(TeachingOracle, ABottleBroughtBackFromAPourAcrossTheTableIsTurnedWhereItsHeadingWillNotGo) {
  TaughtPouring run;
  teachFirstSteps(run, 2927809976218278ULL, 13);
  ASSERT_EQ(run.plan[11].str(), "pour whitec bottle tablel");
  ASSERT_EQ(run.plan[12].str(), "place-side bottle tabler");
  const auto facts = pouring().readFacts(run.world);
  EXPECT_TRUE(holds(facts, "(under bottle tabler)") && holds(facts, "(side bottle air)"))
      << "the bottle is not standing on the right part";
}

// Which skill serves which operator is the scenario's declaration: the stacking domain with its
// operators renamed is taught by declaring the renamed operators' skills, with no code.
TEST(TeachingOracle, AnOperatorOfAUsersDomainIsTaughtThroughItsDeclaredSkill) {
  const std::string src = OCTAMP_SOURCE_DIR;
  std::ifstream in(src + "/scenarios/stacking/domain.pddl");
  std::string domain((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"pick-top", "grab"}, {"place-top", "put-on"}})
    for (auto at = domain.find(from); at != std::string::npos; at = domain.find(from)) domain.replace(at, from.size(), to);
  const std::string dir = test::scratch_path("renamed").string();
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/domain.pddl") << domain;
  std::ifstream scenario_in(src + "/scenarios/stacking/scenario.yaml");
  std::string scenario((std::istreambuf_iterator<char>(scenario_in)), std::istreambuf_iterator<char>());
  scenario.replace(scenario.find("domain: scenarios/stacking/domain.pddl"), 38, "domain: " + dir + "/domain.pddl");
  const auto cut = scenario.find("teacher:");
  const std::string head = scenario.substr(0, cut);
  const auto write = [&](const std::string& teacher) {
    std::string text = head + teacher;
    // the keying names operators too
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"pick-top:", "grab:"}, {"place-top:", "put-on:"}})
      if (const auto at = text.find(from); at != std::string::npos) text.replace(at, from.size(), to);
    std::ofstream(dir + "/scenario.yaml") << text;
    return scenario::load_scenario(dir + "/scenario.yaml", src);
  };
  const sim::TaskScene scene(write("teacher:\n  grab: {skill: grasp-from-above, object: 1}\n"
                                   "  put-on: {skill: set-down-from-above, object: 1, target: 2}\n"));
  sim::TeachingOracle teacher(scene, 5);
  std::uint64_t seed = 0;
  sim::World world(scene.model());
  auto realised = sim::ScenarioRealiser(scene).realise(world, statespace::draw_state(scene.spec().initial_states, seed), seed);
  auto plan = execution::TaskPlanner(scene.spec()).plan(realised.observed).plan;
  for (seed = 1; plan.empty(); ++seed) {  // a seed whose scene is not already the goal
    realised = sim::ScenarioRealiser(scene).realise(world, statespace::draw_state(scene.spec().initial_states, seed), seed);
    plan = execution::TaskPlanner(scene.spec()).plan(realised.observed).plan;
  }
  ASSERT_EQ(plan.front().name, "grab");
  sim::Robot robot(scene.model());
  const auto taught = teacher.demonstrate(world, robot, {{}, plan.at(0), plan.size() > 1 ? plan[1] : schema::SymbolicAction{}});
  EXPECT_TRUE(taught.completed) << taught.failure;
  EXPECT_NE(robot.gripper().graspedBody(world), -1) << "the grab leaves the box in the hand";

  // a skill the teacher does not have, or a declaration it cannot perform, is the file's error
  const auto rejected = [&](const std::string& teacher_section, const std::string& cause) {
    const sim::TaskScene bad(write(teacher_section));
    try {
      sim::TeachingOracle t(bad, 5);
      ADD_FAILURE() << "expected '" << cause << "'";
    } catch (const scenario::ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find(cause), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(dir + "/scenario.yaml:"), std::string::npos) << e.what();
    }
  };
  rejected("teacher:\n  grab: {skill: juggle}\n", "no skill is called 'juggle'");
  rejected("teacher:\n  grab: {skill: grasp-from-above, grip: handle}\n", "grip 'handle' is none of rim, bottom, over-neck");
  rejected("teacher:\n  put-on: {skill: set-down-from-above, object: 1}\n", "needs the 'target' argument");
  // an operator without a declared skill is asked for in vain
  const sim::TaskScene partial(write("teacher:\n  put-on: {skill: set-down-from-above, object: 1, target: 2}\n"));
  sim::TeachingOracle unsure(partial, 5);
  sim::World w2(partial.model());
  sim::Robot r2(partial.model());
  EXPECT_THROW((void)unsure.demonstrate(w2, r2, {{}, plan.at(0), {}}), std::invalid_argument);
}

// The teacher reads an object's size from the model; for the paper's cups and bottle those are
// exactly the dimensions scripts/gen_containers.py writes (height 0.09 m and 0.20 m, 3 mm
// half-thick floor plates).
TEST(TeachingOracle, TheObjectsSizesAreTheModelsOwn) {
  const auto& cup = pouring().geometry("whitec");
  EXPECT_EQ(cup.height, 0.09);
  EXPECT_EQ(cup.floor, 0.006);
  EXPECT_NEAR(cup.radius, 0.037, 0.001);
  const auto& bottle = pouring().geometry("bottle");
  EXPECT_EQ(bottle.height, 0.2);
  EXPECT_EQ(bottle.floor, 0.006);
  EXPECT_NEAR(bottle.radius, 0.040, 0.001);
  const auto& box = stacking().geometry("whiteb");
  EXPECT_GT(box.height, 0.0);
  EXPECT_EQ(box.floor, box.height);  // one geom
  EXPECT_THROW((void)pouring().geometry("teapot"), scenario::ScenarioError);
}
