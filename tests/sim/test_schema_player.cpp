// The schema player's scene check (PlayerConfig::scene_check_clearance, max_frame_turn): a
// stored side pick replayed with a neighbour standing in its learned corridor strikes it as
// stored, and comes in through another of the cup's symmetric frames when the check is on.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/execution/context_keyer.hpp"
#include "core/execution/task_planner.hpp"
#include "core/statespace/initial_states.hpp"
#include "sim/execution/demonstration_recorder.hpp"
#include "sim/execution/execution_loop.hpp"
#include "core/schema/knowledge_base.hpp"
#include "core/schema/schema_builder.hpp"
#include "sim/scenario/scenario_realiser.hpp"
#include "sim/scenario/target_frame.hpp"
#include "tests/scratch_path.hpp"

namespace {

using namespace octamp;

const sim::TaskScene& pouring() {
  static const sim::TaskScene scene(scenario::load_task_scenario("pouring", OCTAMP_SOURCE_DIR));
  return scene;
}

// the first seed whose plan starts with a side pick of a cup
std::uint64_t sidePickSeed(const std::vector<statespace::SymbolicState>& states) {
  for (std::uint64_t s = 1; s < 200; ++s) {
    sim::World world(pouring().model());
    const auto realised = sim::ScenarioRealiser(pouring()).realise(world, statespace::draw_state(states, s), s);
    const auto plan = execution::TaskPlanner(pouring().spec()).plan(realised.observed).plan;
    if (!plan.empty() && plan[0].name == "pick-side" && plan[0].args[0] != "bottle") return s;
  }
  ADD_FAILURE() << "no pouring seed starts with a side pick of a cup";
  return 0;
}

}  // namespace

TEST(SchemaPlayer, ASidePickWhoseCorridorIsTakenComesInThroughAnotherSymmetricFrameWhenTheSceneIsChecked) {
  const auto states = scenario::load_task_scenario("pouring", OCTAMP_SOURCE_DIR).initial_states;
  const std::uint64_t seed = sidePickSeed(states);
  // learned by the action alone, so the pick is found by its action
  const std::string path = test::scratch_path("player-corridor.sqlite").string();
  std::filesystem::remove(path);
  schemadb::OpenOptions open;
  open.sync_to_disk = false;
  schemadb::SchemaDatabase db(path, open);
  sim::LoopConfig loop;
  loop.mode = schema::KeyKind::SingleAction;
  sim::TeachingOracle teacher(pouring(), seed);
  (void)sim::ExecutionLoop(pouring(), db, &teacher, loop).solve(seed);

  // the same scene again, and the pick as the plan has it
  const auto scene_of = [&](sim::World& world) {
    return sim::ScenarioRealiser(pouring()).realise(world, statespace::draw_state(states, seed), seed);
  };
  sim::World probe(pouring().model());
  const auto plan = execution::TaskPlanner(pouring().spec()).plan(scene_of(probe).observed).plan;
  const schema::SymbolicAction pick = plan.at(0);
  const std::string cup = pick.args.at(0);
  const auto stored = db.find_single_action(pick);
  ASSERT_TRUE(stored.has_value()) << "the teacher's " << pick.str() << " was not learned";
  const schema::Schema schema = schema::bind_target(stored->schema, cup);

  // where the stored pick closes the fingers, from the scene as it stands: the hand comes in
  // along its tool axis, so a neighbour 14 cm back along it stands in the corridor
  const double dt = pouring().model().timestep();
  sim::Robot probe_robot(pouring().model());
  const Pose base = sim::robotBase(probe);
  Pose hand = base.inverse() * probe_robot.arm().tcpPose(probe);
  const Pose frame = base.inverse() * sim::targetFrame(pouring(), probe, cup, sim::worldYaw(probe, schema.frame_yaw));
  Pose grasp;
  for (const schema::Behaviour* leaf : schema.leaves()) {
    const motion::Trajectory t = leaf->primitive->generate_in_world(hand, frame, dt);
    if (t.empty()) continue;
    hand = t.back().pose;
    if (leaf->gripper_at_end == motion::GripperCommand::Close) {
      grasp = base * hand;
      break;
    }
  }
  Eigen::Vector3d along = grasp.orientation * Eigen::Vector3d::UnitZ();
  along.z() = 0.0;
  ASSERT_GT(along.norm(), 0.7) << "a side grasp: the tool axis is level";
  along.normalize();
  const Eigen::Vector3d cup_at = probe.bodyPose(pouring().objectBody(cup)).position;
  const Eigen::Vector3d in_the_way = cup_at - 0.14 * along;
  // the other cup goes there, standing on the table
  const std::string other = cup == "whitec" ? "redc" : "whitec";
  const Pose obstacle{Eigen::Vector3d(in_the_way.x(), in_the_way.y(), cup_at.z()), Eigen::Quaterniond::Identity()};
  ASSERT_GT(in_the_way.x(), 0.43) << "the corridor leaves the table at the front";
  ASSERT_LT(in_the_way.x(), 0.67);
  ASSERT_LT(std::abs(in_the_way.y()), 0.24) << "the corridor leaves the table at the side";

  const auto replay = [&](const sim::PlayerConfig& config, bool decline_struck = false) {
    sim::World world(pouring().model());
    (void)scene_of(world);
    const std::string body = pouring().model().bodyName(pouring().objectBody(other));
    world.setBodyPose(body, obstacle);
    sim::Robot robot(pouring().model());
    robot.wait(world, 0.5);  // the moved cup settles on the part
    const Eigen::Vector3d before = world.bodyPose(body).position;
    const sim::PlayOutcome played = sim::SchemaPlayer(pouring(), config).play(world, robot, schema, decline_struck);
    robot.wait(world, 0.5);
    const double moved = (world.bodyPose(body).position - before).norm();
    const bool holds = robot.gripper().graspedBody(world) == pouring().objectBody(cup);
    return std::make_tuple(played, moved, holds);
  };
  // as stored: the arm goes through the corridor and meets the cup standing there
  const auto [stored_play, stored_moved, stored_holds] = replay(sim::PlayerConfig{});
  EXPECT_TRUE(!stored_play.completed || stored_moved > 0.01 || !stored_holds)
      << "the neighbour moved " << stored_moved << " m: it was not in the corridor";
  // checked: the same motion in a turned frame of the cup, which is taken and nothing else moved
  sim::PlayerConfig checked;
  checked.scene_check_clearance = 0.003;
  checked.max_frame_turn = 1.6;
  const auto [checked_play, checked_moved, checked_holds] = replay(checked);
  EXPECT_NE(checked_play.frame_turn, 0.0) << "a clear frame was found";
  EXPECT_EQ(stored_play.frame_turn, 0.0);
  EXPECT_TRUE(checked_play.completed) << checked_play.failure << " (frame turned " << checked_play.frame_turn << " rad)";
  EXPECT_TRUE(checked_holds);
  EXPECT_LT(checked_moved, 0.005);
  // rehearsed for strikes, with a teacher there to ask (loop.ask_when_struck): the stored pick
  // is not played, nothing moves, and the reason names what the arm would have pressed into
  sim::PlayerConfig asking;
  asking.decline_struck_clearance = 0.003;
  const auto [asked_play, asked_moved, asked_holds] = replay(asking, true);
  EXPECT_TRUE(asked_play.declined) << asked_play.failure;
  EXPECT_NE(asked_play.failure.find("into " + pouring().model().bodyName(pouring().objectBody(other))), std::string::npos)
      << asked_play.failure;
  EXPECT_LT(asked_moved, 1e-3);
  EXPECT_FALSE(asked_holds);
  // with nobody to ask, the same check changes nothing: played as stored
  const auto [unasked_play, unasked_moved, unasked_holds] = replay(asking, false);
  EXPECT_FALSE(unasked_play.declined);
  EXPECT_EQ(unasked_play.completed, stored_play.completed);
  EXPECT_NEAR(unasked_moved, stored_moved, 1e-9);
}

namespace {

// The largest distance between the hand and the pose it is given while the stored first action
// of stacking seed 1 is replayed with the arm's Cartesian speed limits scaled by `arm_speed`
// (a teacher that was faster than the replaying arm); the limits must be the arm's again after.
double largestLagOfAReplay(double arm_speed, const sim::PlayerConfig& config) {
  static const sim::TaskScene stacking(scenario::load_task_scenario("stacking", OCTAMP_SOURCE_DIR));
  static const auto states = scenario::load_task_scenario("stacking", OCTAMP_SOURCE_DIR).initial_states;
  const std::uint64_t seed = 1;
  schemadb::OpenOptions open;
  open.sync_to_disk = false;
  schemadb::SchemaDatabase db(":memory:", open);
  sim::TeachingOracle teacher(stacking, seed);
  (void)sim::ExecutionLoop(stacking, db, &teacher).solve(seed);
  sim::World world(stacking.model());
  const auto realised = sim::ScenarioRealiser(stacking).realise(world, statespace::draw_state(states, seed), seed);
  const auto plan = execution::TaskPlanner(stacking.spec()).plan(realised.observed).plan;
  const execution::ContextKeyer keyer(stacking.spec(), schema::KeyKind::Context);
  const auto stored = db.find(keyer.key_at(plan, 0).lookup);
  EXPECT_TRUE(stored.has_value()) << plan.at(0).str();
  if (!stored) return 0.0;
  const schema::Schema schema = schema::bind_target(stored->schema, keyer.target_object(plan[0]));
  sim::Robot robot(stacking.model());
  const sim::ControllerConfig normal = robot.arm().config();
  robot.arm().setSpeedLimits(normal.max_linear_speed * arm_speed, normal.max_angular_speed * arm_speed);
  double lag = 0.0;
  robot.setObserver([&](const sim::World& w) {
    lag = std::max(lag, (robot.arm().tcpPose(w).position - robot.arm().target().position).norm());
  });
  const sim::PlayOutcome played = sim::SchemaPlayer(stacking, config).play(world, robot, schema);
  EXPECT_TRUE(played.completed) << played.failure;
  EXPECT_EQ(robot.arm().config().max_linear_speed, normal.max_linear_speed * arm_speed);
  EXPECT_EQ(robot.arm().config().max_angular_speed, normal.max_angular_speed * arm_speed);
  return lag;
}

}  // namespace

// Phase stopping (PlayerConfig::lag_distance): an arm slowed to a third of the speed its stored
// pick was taught at falls behind the stored path, and the hand then cuts across to where the
// path's clock has run on; with the clock waiting for the hand, the hand stays near the point
// of the path it is given.
TEST(SchemaPlayer, PhaseStoppingKeepsASlowedHandOnItsStoredPath) {
  sim::PlayerConfig free;
  free.speed_headroom = 1.0;  // the arm's own limits, so that the slowed arm cannot catch up
  const double free_running = largestLagOfAReplay(1.0 / 3.0, free);
  sim::PlayerConfig waiting = free;
  waiting.lag_distance = 0.005;
  const double phase_stopped = largestLagOfAReplay(1.0 / 3.0, waiting);
  EXPECT_GT(free_running, 0.05) << "the slowed arm should fall behind a free-running path";
  EXPECT_LT(phase_stopped, 0.5 * free_running);
  std::printf("largest lag of the hand behind its path: %.3f m free-running, %.3f m phase-stopped\n", free_running,
              phase_stopped);
}

// Speed headroom (PlayerConfig::speed_headroom): a path taught faster than the replaying arm's
// limits (here the arm at 0.8 of the teacher's) leaves the hand ever further behind, since each
// control step restarts the command from the reference; with the limits raised while the
// stored motion plays (the default, 2), the hand keeps up.
TEST(SchemaPlayer, SpeedHeadroomLetsAHandKeepUpWithAPathTaughtFaster) {
  sim::PlayerConfig same;
  same.speed_headroom = 1.0;
  const double same_limits = largestLagOfAReplay(0.8, same);
  const double raised = largestLagOfAReplay(0.8, sim::PlayerConfig{});
  EXPECT_LT(raised, 0.8 * same_limits);
  std::printf("largest lag of the hand behind its path: %.3f m at the arm's limits, %.3f m with %.1fx headroom\n",
              same_limits, raised, sim::PlayerConfig{}.speed_headroom);
}

// Fingers the other way up (PlayerConfig::finger_roll_turn): the side pick of the bottle of
// pouring seed 15, taught with the wrist (A7) wound 2.5 rad one way and replayed with it wound
// 1 rad the other, turns the hand from down to level the way that runs the arm into a limit: as
// stored the hand stops short and the fingers close on nothing ("end pose blocked"), as the
// stored side picks after a placement did in the pouring sequences ("not reachable"). Turned
// half a turn about the tool axis, the same grasp closes on the bottle, the fingers swapped.
// Replayed from where it was taught, the stored way reaches and is played.
TEST(SchemaPlayer, ASidePickThatWouldRunTheWristIntoItsLimitIsPlayedWithTheFingersTheOtherWayUp) {
  const auto states = scenario::load_task_scenario("pouring", OCTAMP_SOURCE_DIR).initial_states;
  const std::uint64_t seed = 15;
  const auto scene_of = [&](sim::World& world) {
    return sim::ScenarioRealiser(pouring()).realise(world, statespace::draw_state(states, seed), seed);
  };
  const auto wound = [&](sim::World& world, sim::Robot& robot, double a7) {
    sim::JointVector q = robot.arm().config().posture;
    q[6] = a7;
    sim::setArmConfiguration(world, robot.arm().layout(), q);
    robot.arm().holdCurrent(world);
  };
  const int bottle = pouring().objectBody("bottle");
  // the pick, and the pour after it, as the teacher does them from a wrist wound +2.5 rad
  std::vector<schema::Schema> taught;
  {
    sim::World world(pouring().model());
    std::vector<std::string> atoms = scene_of(world).observed;
    const auto planned = execution::TaskPlanner(pouring().spec()).plan(atoms);
    EXPECT_GT(planned.plan.size(), 3u);
    EXPECT_EQ(planned.plan.at(0).str(), "pick-side bottle tabler");
    sim::Robot robot(pouring().model());
    wound(world, robot, 2.5);
    sim::TeachingOracle teacher(pouring(), seed);
    for (std::size_t t = 0; t < 3; ++t) {
      // each schema in its target's frame (scenario.yaml): the bottle, the cup, the part
      const std::string target = t == 0 ? "bottle" : t == 1 ? planned.plan[t].args.at(0) : planned.plan[t].args.at(1);
      sim::DemonstrationRecorder recorder(pouring(), robot, target, "oracle");
      robot.setObserver([&](const sim::World& w) { recorder.sample(w); });
      EXPECT_TRUE(teacher.demonstrate(world, robot, {t > 0 ? planned.plan[t - 1] : schema::SymbolicAction{}, planned.plan[t], planned.plan[t + 1]}).completed);
      robot.setObserver({});
      std::vector<schema::Condition> post;
      for (const auto& atom : execution::TaskPlanner::adds(planned.task, planned.plan[t], atoms)) {
        const schema::SymbolicAction a = schema::SymbolicAction::parse(atom);
        post.push_back(schema::condition_from_atom(a.name, a.args));
      }
      taught.push_back(schema::learn_from_demonstration(schema::make_abstract_schema("step" + std::to_string(t), target, post),
                                                        recorder.finish()));
      robot.wait(world, 0.5);
      atoms = pouring().readFacts(world);
    }
  }
  const schema::Schema& schema = taught.at(0);
  const auto replay = [&](const sim::PlayerConfig& config, double a7) {
    sim::World world(pouring().model());
    (void)scene_of(world);
    sim::Robot robot(pouring().model());
    wound(world, robot, a7);
    const sim::PlayOutcome played = sim::SchemaPlayer(pouring(), config).play(world, robot, schema);
    return std::make_pair(played, robot.gripper().graspedBody(world) == bottle);
  };
  sim::PlayerConfig as_stored;
  as_stored.finger_roll_turn = M_PI;
  const auto [stored_play, stored_holds] = replay(as_stored, -1.0);
  EXPECT_FALSE(stored_play.completed || stored_holds) << "the stored way went through";
  EXPECT_NE(stored_play.failure.find("end pose"), std::string::npos) << stored_play.failure;
  EXPECT_FALSE(stored_play.fingers_rolled);
  const auto [chosen_play, chosen_holds] = replay(sim::PlayerConfig{}, -1.0);
  EXPECT_TRUE(chosen_play.completed) << chosen_play.failure;
  EXPECT_TRUE(chosen_holds);
  EXPECT_TRUE(chosen_play.fingers_rolled);
  const auto [home_play, home_holds] = replay(sim::PlayerConfig{}, 2.5);
  EXPECT_TRUE(home_play.completed && home_holds) << home_play.failure;
  EXPECT_FALSE(home_play.fingers_rolled) << "from where it was taught the stored way reaches";

  // the bottle 0.35 m further from the robot than it stands (beyond the arm, within the
  // schema's reach radius, so not preempted): no way of the pick reaches in rehearsal; the
  // player plays it, and the arm stops short of it. From a reachable start it goes through.
  const auto out_of_reach = [&] {
    sim::World world(pouring().model());
    (void)scene_of(world);
    sim::Robot robot(pouring().model());
    wound(world, robot, -1.0);
    Pose far = world.bodyPose("bottle");
    Eigen::Vector3d away = far.position - world.bodyPose(robot.arm().layout().base_body).position;
    away.z() = 0.0;
    far.position += 0.35 * away.normalized();
    world.setBodyPose("bottle", far);
    world.forward();
    const double t0 = world.time();
    const Eigen::Vector3d hand = robot.arm().tcpPose(world).position;
    const sim::PlayOutcome played = sim::SchemaPlayer(pouring(), sim::PlayerConfig{}).play(world, robot, schema);
    const double moved = (robot.arm().tcpPose(world).position - hand).norm();
    return std::make_tuple(played, world.time() - t0, moved);
  };
  const auto [played_far, played_dt, played_moved] = out_of_reach();
  EXPECT_FALSE(played_far.declined);
  EXPECT_FALSE(played_far.completed);
  EXPECT_NE(played_far.failure.find("end pose"), std::string::npos) << played_far.failure;
  EXPECT_GT(played_dt, 0.0);
  {
    sim::World world(pouring().model());
    (void)scene_of(world);
    sim::Robot robot(pouring().model());
    wound(world, robot, 2.5);
    const sim::PlayOutcome reached = sim::SchemaPlayer(pouring(), sim::PlayerConfig{}).play(world, robot, schema);
    EXPECT_TRUE(reached.completed && !reached.declined) << reached.failure;
  }

  // the pour and the placement after the pick with the fingers swapped: the bottle is held the
  // other way up against the demonstrations, so the placement follows the bottle's demonstrated
  // path (GraspMapping::TurnedObject / Object) and sets it down upright; along the demonstrated
  // hand path (allowed with turn_grasp_angle = pi) it comes down on its mouth
  ASSERT_TRUE(taught[1].held && taught[2].held) << "the pour and the placement begin with the bottle in the hand";
  const auto after_the_pick = [&](double turn_grasp_angle) {
    sim::World world(pouring().model());
    (void)scene_of(world);
    sim::Robot robot(pouring().model());
    wound(world, robot, -1.0);
    sim::PlayerConfig config;
    config.turn_grasp_angle = turn_grasp_angle;
    const sim::SchemaPlayer player(pouring(), config);
    for (const schema::Schema& s : taught) {
      const sim::PlayOutcome played = player.play(world, robot, s);
      EXPECT_TRUE(played.completed) << played.failure;
      robot.wait(world, 0.5);
    }
    return pouring().readFacts(world);
  };
  const auto holds_fact = [](const std::vector<std::string>& facts, const char* fact) {
    return std::find(facts.begin(), facts.end(), fact) != facts.end();
  };
  const auto mapped = after_the_pick(M_PI / 2.0);
  EXPECT_TRUE(holds_fact(mapped, "(in whitec water)"));
  EXPECT_TRUE(holds_fact(mapped, "(under bottle tabler)")) << "the bottle should stand upright on the right part";
  const auto hand_path = after_the_pick(M_PI);
  EXPECT_TRUE(holds_fact(hand_path, "(on bottle tabler)")) << "along the demonstrated hand path the bottle lands on its mouth";
}

// The fingers the other way up for a pick from above: the hand closes along the object's axis,
// so turned half a turn about the tool axis it holds the object as stored, turned about its own
// axis. Of the two, the way that turns the wrist less is played (the stored one ran A7 to -2.84
// rad in a pouring replay, and the placement after it into A7's limit). Stacking seed 1's first
// pick, taught from the rest posture, replayed from a wrist wound 2 rad past where it ended.
TEST(SchemaPlayer, APickFromAboveIsPlayedWithTheFingersTheWayThatTurnsTheWristLess) {
  static const sim::TaskScene stacking(scenario::load_task_scenario("stacking", OCTAMP_SOURCE_DIR));
  const auto states = scenario::load_task_scenario("stacking", OCTAMP_SOURCE_DIR).initial_states;
  const std::uint64_t seed = 1;
  const auto scene_of = [&](sim::World& world) {
    return sim::ScenarioRealiser(stacking).realise(world, statespace::draw_state(states, seed), seed);
  };
  const auto a7_of = [](const sim::World& world, const sim::Robot& robot) {
    return world.raw()->qpos[robot.arm().layout().qpos[6]];
  };
  schema::Schema schema;
  std::string box;
  double a7_taught = 0.0;  // A7 where the teacher's fingers closed
  {
    sim::World world(stacking.model());
    const auto realised = scene_of(world);
    const auto planned = execution::TaskPlanner(stacking.spec()).plan(realised.observed);
    ASSERT_GT(planned.plan.size(), 1u);
    ASSERT_EQ(planned.plan[0].name, "pick-top");
    box = planned.plan[0].args.at(0);
    sim::Robot robot(stacking.model());
    sim::TeachingOracle teacher(stacking, seed);
    sim::DemonstrationRecorder recorder(stacking, robot, box, "oracle");
    robot.setObserver([&](const sim::World& w) {
      recorder.sample(w);
      if (robot.gripper().graspedBody(w) < 0) a7_taught = a7_of(w, robot);
    });
    ASSERT_TRUE(teacher.demonstrate(world, robot, {{}, planned.plan[0], planned.plan[1]}).completed);
    robot.setObserver({});
    std::vector<schema::Condition> post;
    for (const auto& atom : execution::TaskPlanner::adds(planned.task, planned.plan[0], realised.observed)) {
      const schema::SymbolicAction a = schema::SymbolicAction::parse(atom);
      post.push_back(schema::condition_from_atom(a.name, a.args));
    }
    schema = schema::learn_from_demonstration(schema::make_abstract_schema("pick", box, post), recorder.finish());
  }
  struct Replay {
    sim::PlayOutcome played;
    bool holds = false;
    double a7_travel = 0.0;  // from the start to where the fingers closed
  };
  const auto replay = [&](const sim::PlayerConfig& config, double a7_start) {
    sim::World world(stacking.model());
    (void)scene_of(world);
    sim::Robot robot(stacking.model());
    sim::JointVector q = robot.arm().config().posture;
    q[6] = a7_start;
    sim::setArmConfiguration(world, robot.arm().layout(), q);
    robot.arm().holdCurrent(world);
    Replay r;
    robot.setObserver([&](const sim::World& w) {
      if (robot.gripper().graspedBody(w) < 0) r.a7_travel = std::abs(a7_of(w, robot) - a7_start);
    });
    r.played = sim::SchemaPlayer(stacking, config).play(world, robot, schema);
    r.holds = robot.gripper().graspedBody(world) == stacking.objectBody(box);
    return r;
  };
  const double start = a7_taught + (a7_taught < 0.0 ? 2.0 : -2.0);
  sim::PlayerConfig as_stored;
  as_stored.finger_roll_turn = M_PI;
  const Replay stored = replay(as_stored, start);
  ASSERT_TRUE(stored.played.completed && stored.holds) << stored.played.failure;
  EXPECT_FALSE(stored.played.fingers_rolled);
  EXPECT_GT(stored.a7_travel, 1.7) << "as stored the wrist turns back to where it was taught";
  const Replay chosen = replay(sim::PlayerConfig{}, start);
  EXPECT_TRUE(chosen.played.completed) << chosen.played.failure;
  EXPECT_TRUE(chosen.holds);
  EXPECT_TRUE(chosen.played.fingers_rolled);
  EXPECT_LT(chosen.a7_travel, 1.4) << "the fingers the other way up turn the wrist by pi - 2 rad";
  const Replay home = replay(sim::PlayerConfig{}, 0.0);  // from where it was taught
  EXPECT_TRUE(home.played.completed && home.holds) << home.played.failure;
  EXPECT_FALSE(home.played.fingers_rolled);
}
