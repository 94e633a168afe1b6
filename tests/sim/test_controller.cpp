// The Cartesian controller reaches random reachable poses within 5 mm and 2 degrees, and says
// when a target is out of reach or the arm is blocked.

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "core/motion/roll_reversal.hpp"
#include "sim/control/robot.hpp"
#include "sim/control/scripted.hpp"
#include "tests/sim/sim_test_support.hpp"

namespace octamp::sim {
namespace {

using Controller = testing::MujocoWarningsFail;

/// `count` TCP poses of random configurations up to `spread` rad per joint from the rest
/// posture, inside the working range by more than the controller's own margin and above the
/// boxes: reachable by construction, and the hand meets nothing at them.
std::vector<Pose> randomTargets(CartesianController& arm, double spread, int count) {
  const ArmLayout& layout = arm.layout();
  const ControllerConfig& config = arm.config();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<Pose> targets;
  while (static_cast<int>(targets.size()) < count) {
    JointVector q = config.posture;
    for (int i = 0; i < kArmJoints; ++i) {
      const double lo = std::max(layout.lower[i], -config.self_contact_range[i]) + 0.05;
      const double hi = std::min(layout.upper[i], config.self_contact_range[i]) - 0.05;
      q[i] = std::clamp(q[i] + spread * unit(rng), lo, hi);
    }
    const Pose target = arm.forwardKinematics(q);
    if (target.position.z() >= 0.85 && target.position.x() >= 0.3) targets.push_back(target);
  }
  return targets;
}

/// How one motion of a chain ended: its status and how far the TCP is from the target.
struct ChainedMotion {
  MotionStatus status = MotionStatus::Moving;
  double position_error = 0.0;
  double angle_error = 0.0;
};

/// Moves through 100 randomTargets(spread) one after the other, each from where the last
/// ended, so far-apart postures follow each other.
std::vector<ChainedMotion> runChain(double spread) {
  testing::RestingCell cell("stacking");
  auto& [model, world, robot] = cell;
  std::vector<ChainedMotion> out;
  for (const Pose& target : randomTargets(robot.arm(), spread, 100)) {
    const MotionResult r = robot.moveTo(world, target, 20.0);
    const Pose actual = robot.arm().tcpPose(world);
    out.push_back({r.status, (actual.position - target.position).norm(),
                   actual.orientation.angularDistance(target.orientation)});
  }
  return out;
}

TEST_F(Controller, ReachesRandomReachablePosesWithin5mmAnd2Degrees) {
  // up to 1 rad per joint: without the controller's joint-space detour 47 of these 100 ended
  // short of their target (the straight line stalls at a joint limit or on the wrong elbow
  // branch); with it none do
  const std::vector<ChainedMotion> chain = runChain(1.0);
  for (std::size_t n = 0; n < chain.size(); ++n) {
    EXPECT_EQ(chain[n].status, MotionStatus::Reached) << "pose " << n + 1 << ": " << toString(chain[n].status);
    EXPECT_LT(chain[n].position_error, 0.005) << "pose " << n + 1;
    EXPECT_LT(chain[n].angle_error, 2.0 * std::numbers::pi / 180.0) << "pose " << n + 1;
  }
}

TEST_F(Controller, DetoursBetweenFarApartPosturesDoNotDriveTheArmIntoAnything) {
  // up to 1.2 rad per joint: many need a joint-space detour, and a detour's straight joint path
  // can sweep the hand through the robot's own base or the table. The path is checked before
  // it is taken, so no motion ends Blocked (before the check 2 of these did, against the
  // base); at most one may run out of its 20 s
  const std::vector<ChainedMotion> chain = runChain(1.2);
  int reached = 0;
  for (std::size_t n = 0; n < chain.size(); ++n) {
    EXPECT_NE(chain[n].status, MotionStatus::Blocked) << "pose " << n + 1;
    reached += chain[n].status == MotionStatus::Reached ? 1 : 0;
  }
  EXPECT_GE(reached, 99);
}

TEST_F(Controller, ReachesATargetGivenInAnObjectsFrame) {
  testing::RestingCell cell("stacking");
  auto& [model, world, robot] = cell;
  // 12 cm above blueB's centre, pointing down along the box's -z, pinch along its x
  const Pose box = world.bodyPose("blueB");
  const Pose box_T_tcp{Eigen::Vector3d(0.0, 0.0, 0.12),
                       Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()))};
  robot.arm().setTarget(box, box_T_tcp);
  while (robot.arm().status() == MotionStatus::Moving && world.time() < 10.0) robot.step(world);
  ASSERT_EQ(robot.arm().status(), MotionStatus::Reached) << toString(robot.arm().status());
  const Eigen::Isometry3d expected = toIsometry(box) * toIsometry(box_T_tcp);
  const Pose actual = robot.arm().tcpPose(world);
  EXPECT_LT((actual.position - expected.translation()).norm(), 0.005);
  EXPECT_LT(actual.orientation.angularDistance(Eigen::Quaterniond(expected.rotation())), 2.0 * std::numbers::pi / 180.0);
}

TEST_F(Controller, ReportsAFarTargetAsNotReachable) {
  testing::RestingCell cell("stacking");
  auto& [model, world, robot] = cell;
  const Pose far{Eigen::Vector3d(1.6, 0.0, 1.0), robot.arm().tcpPose(world).orientation};
  const MotionResult r = robot.moveTo(world, far, 15.0);
  EXPECT_EQ(r.status, MotionStatus::NotReachable) << toString(r.status);
}

TEST_F(Controller, ReportsPushingIntoTheTableAsBlocked) {
  testing::RestingCell cell("stacking");
  auto& [model, world, robot] = cell;
  // between the boxes, 5 cm under the table top
  const Pose tcp = robot.arm().tcpPose(world);
  const Pose into{Eigen::Vector3d(0.55, 0.09, 0.65), tcp.orientation};
  const MotionResult r = robot.moveTo(world, into, 10.0);
  EXPECT_EQ(r.status, MotionStatus::Blocked) << toString(r.status);
  // and it recovers: a free target is reached again afterwards
  const MotionResult back = robot.moveTo(world, tcp, 10.0);
  EXPECT_EQ(back.status, MotionStatus::Reached) << toString(back.status);
}

TEST_F(Controller, AnArmRestingOutsideTheWorkingRangeIsNotSnappedBackInOneStep) {
  // A6 at 104 degrees: outside the IK's working range of 100 (and short of the self-contact
  // at 105). Clamping the reference into the range in one 5 ms step asked for about 20 rad/s.
  const Model model = Model::scene("stacking");
  World world(model);
  Robot robot(model);
  JointVector q = robot.arm().config().posture;
  q[5] = 104.0 * std::numbers::pi / 180.0;
  setArmConfiguration(world, robot.arm().layout(), q);
  robot.arm().holdCurrent(world);
  const ArmLayout& arm = robot.arm().layout();
  const double dt = model.raw()->opt.timestep;
  double reference_peak = 0.0;  // the reference's A6 speed: what the impedance is asked to follow
  double actual_peak = 0.0;
  double previous = robot.arm().referenceJoints()[5];
  robot.setObserver([&](const World& w) {
    const double now = robot.arm().referenceJoints()[5];
    reference_peak = std::max(reference_peak, std::abs(now - previous) / dt);
    previous = now;
    actual_peak = std::max(actual_peak, std::abs(w.raw()->qvel[arm.dof[5]]));
  });
  const Pose tcp = robot.arm().tcpPose(world);
  (void)robot.moveTo(world, {tcp.position + Eigen::Vector3d(0.0, 0.0, 0.05), tcp.orientation}, 5.0);
  const double limit = robot.arm().config().max_joint_speed[5];
  EXPECT_LE(reference_peak, limit * (1.0 + 1e-9)) << "A6 reference peak " << reference_peak << " rad/s";
  EXPECT_LT(actual_peak, limit) << "A6 peak " << actual_peak << " rad/s";
}

TEST_F(Controller, HoldingAnObjectForbidsJointSpaceDetours) {
  // a detour does not keep the hand's orientation: with a box (or a bottle of water) in the
  // hand, a stalled straight line must be reported, not turned into a joint-space swing
  testing::RestingCell cell("stacking");
  auto& [model, world, robot] = cell;
  EXPECT_TRUE(robot.arm().detoursAllowed());
  const ScriptResult picked = pickFromTop(world, robot, "whiteB");
  ASSERT_TRUE(picked.ok) << picked.failure;
  ASSERT_EQ(robot.gripper().graspedBody(world), model.bodyId("whiteB"));
  EXPECT_FALSE(robot.arm().detoursAllowed());
  robot.release(world);
  EXPECT_TRUE(robot.arm().detoursAllowed());
}

TEST_F(Controller, KeepsJointsInsideTheirLimits) {
  testing::RestingCell cell("stacking");
  auto& [model, world, robot] = cell;
  const ArmLayout& arm = robot.arm().layout();
  const ControllerConfig& config = robot.arm().config();
  double margin = 1.0;
  robot.setObserver([&](const World& w) {
    for (int i = 0; i < kArmJoints; ++i) {
      const double q = w.raw()->qpos[arm.qpos[i]];
      // the working range: mechanical limits narrowed by self_contact_range (A6 +-100 degrees);
      // the arm tracks the reference within a few mrad, so allow 0.01 rad past the reference's
      // own 0.03 rad margin
      const double lo = std::max(arm.lower[i], -config.self_contact_range[i]) - 0.01;
      const double hi = std::min(arm.upper[i], config.self_contact_range[i]) + 0.01;
      margin = std::min({margin, q - lo, hi - q});
    }
  });
  // a target behind the robot drives joints towards their limits
  (void)robot.moveTo(world, {Eigen::Vector3d(-0.5, 0.3, 1.2), robot.arm().tcpPose(world).orientation}, 6.0);
  EXPECT_GT(margin, 0.0);
}

// A half turn of the hand about its tool axis from a side-held posture with the last wrist
// joint (A7) at -0.65 rad (the posture of pouring seed 27's cup at tablel): the way round that
// winds A7 down runs into its limit (-2.97 rad) a quarter turn short, the other way round goes
// through to the same end pose. The rehearsal, which the schema player chooses with, says so,
// and the physics agrees; with a load in the hand there is no joint-space detour to save it.
TEST_F(Controller, AHalfTurnThatRunsTheWristIntoItsLimitGoesThroughTheOtherWayRound) {
  testing::RestingCell cell("pouring");
  // named references, not structured bindings: clang 14 (the sanitizer build) cannot capture those
  const Model& model = cell.model;
  World& world = cell.world;
  Robot& robot = cell.robot;
  const JointVector start{0.81, 1.00, -0.25, -1.70, -1.55, 1.34, -0.65};
  setArmConfiguration(world, robot.arm().layout(), start);
  robot.arm().holdCurrent(world);
  robot.arm().setDetoursAllowed(false);
  const Pose from = robot.arm().tcpPose(world);
  const double dt = model.timestep();
  // a half turn over 5 s with smooth ends (peak 0.94 rad/s, under the controller's 1.2 rad/s)
  const auto half_turn = [&](double roll) {
    motion::Trajectory path;
    const int n = static_cast<int>(5.0 / dt);
    for (int i = 0; i <= n; ++i) {
      const double u = static_cast<double>(i) / n;
      const double s = u * u * (3.0 - 2.0 * u);
      path.push_back({u * 5.0, {from.position, from.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(roll * s, Eigen::Vector3d::UnitZ()))}});
    }
    return path;
  };
  const double tool_to_a7 = [&] {
    // which way round of the tool's roll turns A7 down: a small roll, solved
    JointVector q = start;
    q[6] -= 0.1;
    const Pose turned = robot.arm().forwardKinematics(q);
    const Eigen::Quaterniond r = from.orientation.conjugate() * turned.orientation;
    return 2.0 * std::atan2(r.z(), r.w()) < 0.0 ? 1.0 : -1.0;
  }();
  const motion::Trajectory stored = half_turn(-tool_to_a7 * std::numbers::pi);
  const motion::Trajectory other = motion::roll_the_other_way(stored, 2.35);
  ASSERT_NEAR(motion::total_roll(other), -motion::total_roll(stored), 1e-9);
  const auto rehearse = [&](const motion::Trajectory& path) {
    std::vector<Pose> targets;
    for (const auto& p : path) targets.push_back(p.pose);
    return robot.arm().rehearse(targets, std::vector<bool>(targets.size(), false), dt, 0.5);
  };
  // measured: 0.095 stored (a quarter turn short), 0.0013 the other way round (still converging
  // at the end of the rehearsal's half second of settling); the player takes the least
  const double stored_left = rehearse(stored);
  EXPECT_GT(stored_left, 0.05);
  EXPECT_LT(rehearse(other), 0.05 * stored_left);
  // a bound the rehearsal reaches at a stop ends it there (at least the bound, at most the
  // whole rehearsal's residual); a bound it never reaches changes nothing, to the bit
  {
    std::vector<Pose> targets;
    for (const auto& p : stored) targets.push_back(p.pose);
    std::vector<bool> stops(targets.size(), false);
    for (std::size_t i = 99; i < stops.size(); i += 100) stops[i] = true;
    const double whole = robot.arm().rehearse(targets, stops, dt, 0.5);
    const double cut = robot.arm().rehearse(targets, stops, dt, 0.5, 0.5 * whole);
    EXPECT_GE(cut, 0.5 * whole);
    EXPECT_LE(cut, whole);
    EXPECT_EQ(robot.arm().rehearse(targets, stops, dt, 0.5, 2.0 * whole), whole);
    EXPECT_EQ(rehearse(stored), stored_left) << "a rehearsal leaves the controller as it was";
  }
  // and in the physics, each from the same start
  const auto play = [&](const motion::Trajectory& path) {
    setArmConfiguration(world, robot.arm().layout(), start);
    robot.arm().holdCurrent(world);
    for (const auto& p : path) {
      robot.arm().setTarget(p.pose);
      robot.step(world);
    }
    return robot.moveTo(world, path.back().pose, 4.0);
  };
  EXPECT_EQ(robot.arm().jointsAtLimit(), "") << "the start is inside the working range";
  const MotionResult stuck = play(stored);
  EXPECT_NE(stuck.status, MotionStatus::Reached);
  EXPECT_LT(world.raw()->qpos[robot.arm().layout().qpos[6]], -2.8);
  // what holds the arm back, as a failure names it: A7's reference at the IK's clamp
  const std::string held_back = robot.arm().jointsAtLimit();
  EXPECT_NE(held_back.find("A7 at -2.93"), std::string::npos) << held_back;
  EXPECT_NE(held_back.find(" of -2.967 rad"), std::string::npos) << held_back;
  EXPECT_EQ(explainStatus(robot.arm(), MotionStatus::NotReachable), "not reachable (" + held_back + ")");
  const MotionResult through = play(other);
  EXPECT_EQ(through.status, MotionStatus::Reached) << toString(through.status);
  EXPECT_EQ(explainStatus(robot.arm(), through.status), toString(MotionStatus::Reached));
  EXPECT_LT(robot.arm().tcpPose(world).orientation.angularDistance(stored.back().pose.orientation), 0.035);
}

TEST_F(Controller, MotionsStayWithinTheirSpeedLimitsAndStartAndStopSmoothly) {
  // a long move with a large turn of the hand: the TCP and every joint stay under their limits
  // (the reference is limited; the arm tracks it through the impedance, so allow 25 % of lag
  // and catch-up: measured 283 mm/s against the 250 mm/s limit), and the speed ramps up and down
  // instead of jumping (measured at most 6 mm/s change from one 5 ms step to the next)
  testing::RestingCell cell("stacking");
  auto& [model, world, robot] = cell;
  const ControllerConfig& config = robot.arm().config();
  const ArmLayout& arm = robot.arm().layout();
  const double dt = model.raw()->opt.timestep;
  double tcp_peak = 0.0;
  double largest_jump = 0.0;  // change of TCP speed from one step to the next
  double previous_speed = 0.0;
  std::array<double, kArmJoints> joint_peak{};
  Eigen::Vector3d previous = robot.arm().tcpPose(world).position;
  robot.setObserver([&](const World& w) {
    const Eigen::Vector3d p = w.sitePose(arm.tcp_site).position;
    const double speed = (p - previous).norm() / dt;
    tcp_peak = std::max(tcp_peak, speed);
    largest_jump = std::max(largest_jump, std::abs(speed - previous_speed));
    previous_speed = speed;
    previous = p;
    for (int i = 0; i < kArmJoints; ++i) joint_peak[i] = std::max(joint_peak[i], std::abs(w.raw()->qvel[arm.dof[i]]));
  });
  const Pose start = robot.arm().tcpPose(world);
  const Pose goal{start.position + Eigen::Vector3d(0.05, -0.35, -0.15),
                  start.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitZ()))};
  const MotionResult r = robot.moveTo(world, goal, 10.0);
  ASSERT_EQ(r.status, MotionStatus::Reached) << toString(r.status);
  RecordProperty("tcp_peak_mm_per_s", static_cast<int>(1000 * tcp_peak));
  RecordProperty("largest_step_change_mm_per_s", static_cast<int>(1000 * largest_jump));
  EXPECT_GT(tcp_peak, 0.5 * config.max_linear_speed);  // it did move fast enough to test the limit
  EXPECT_LT(tcp_peak, 1.25 * config.max_linear_speed) << "TCP peak " << tcp_peak << " m/s";
  for (int i = 0; i < kArmJoints; ++i) {
    EXPECT_LT(joint_peak[i], 1.25 * config.max_joint_speed[i]) << "A" << i + 1 << " peak " << joint_peak[i];
  }
  // the reference accelerates at config.acceleration: a step changes the speed by a * dt,
  // so even with tracking noise no step comes near a jump to full speed
  EXPECT_LT(largest_jump, 0.2 * config.max_linear_speed) << "largest step-to-step change " << largest_jump;
}


// A rehearsal checked against the scene says where the arm, or what it carries, would press into
// an object, without moving anything and without changing the rehearsal's IK.
TEST_F(Controller, ARehearsalCheckedAgainstTheSceneNamesWhatTheArmWouldStrike) {
  testing::RestingCell cell("pouring");
  World& world = cell.world;
  Robot& robot = cell.robot;
  const Model& model = cell.model;
  world.forward();
  robot.arm().holdCurrent(world);
  const double dt = model.timestep();
  const int bottle = model.bodyId("bottle"), red = model.bodyId("redC"), white = model.bodyId("whiteC");
  RehearsalScene scene;
  scene.world = &world;
  scene.obstacles = {bottle, red, white, model.bodyId("tablel"), model.bodyId("tablem"), model.bodyId("tabler")};
  const Pose from = robot.arm().tcpPose(world);
  // a straight line at 2 mm per step, as the player's trajectories are sampled
  const auto line = [&](const Eigen::Vector3d& to) {
    std::vector<Pose> path;
    const int n = std::max(2, static_cast<int>((to - from.position).norm() / 0.002));
    for (int i = 1; i <= n; ++i) path.push_back({from.position + (to - from.position) * i / n, from.orientation});
    return path;
  };
  const auto stops = [](const std::vector<Pose>& p) { return std::vector<bool>(p.size(), false); };

  // the hand down into the covered bottle on tablel (TCP 5 cm below the red cup's top): the
  // gripper meets the cup or the bottle
  std::vector<Pose> into = line({0.55, 0.18, 0.85});
  const std::size_t deepest = into.size() - 1;
  into.insert(into.end(), into.rbegin() + 1, into.rend());  // and back out
  std::vector<bool> into_stops(into.size(), false);
  into_stops[deepest] = true;
  const RehearsalResult struck = robot.arm().rehearse(into, into_stops, dt, 0.5, scene);
  ASSERT_TRUE(struck.strike.has_value());
  EXPECT_TRUE(struck.strike->body == bottle || struck.strike->body == red) << model.bodyName(struck.strike->body);
  EXPECT_TRUE(robot.arm().isRobotBody(struck.strike->by)) << model.bodyName(struck.strike->by);
  EXPECT_GT(struck.strike->depth, scene.clearance);
  EXPECT_LE(struck.strike->at, deepest) << "the first strike is on the way in, not on the way back";
  EXPECT_EQ(struck.residual, robot.arm().rehearse(into, into_stops, dt, 0.5)) << "the residual is the plain rehearsal's";

  // over the empty middle part, 20 cm above it: nothing struck, and the residual is the plain
  // rehearsal's to the bit
  const std::vector<Pose> over = line({0.55, 0.0, 0.92});
  const RehearsalResult clear = robot.arm().rehearse(over, stops(over), dt, 0.5, scene);
  EXPECT_FALSE(clear.strike.has_value()) << model.bodyName(clear.strike->body);
  EXPECT_EQ(clear.residual, robot.arm().rehearse(over, stops(over), dt, 0.5));

  // the white cup on the right part carried as it stands relative to the hand now. Pressed 5 cm
  // into the part it stands on it strikes nothing (what a carried object rests on when the hand
  // takes it is lifted off, not struck); taken 18 cm over to the empty middle part and pressed
  // into that, it strikes the part
  for (int i = 0; i < 100; ++i) robot.step(world);  // the cup settles onto its part
  ASSERT_TRUE(world.inContact(white, model.bodyId("tabler")));
  RehearsalScene carrying = scene;
  carrying.grasped = white;
  carrying.carried = true;
  const Pose hand = robot.arm().tcpPose(world);
  const auto path = [&](std::initializer_list<Eigen::Vector3d> corners) {
    std::vector<Pose> out;
    Eigen::Vector3d at = hand.position;
    for (const Eigen::Vector3d& to : corners) {
      const int n = std::max(2, static_cast<int>((to - at).norm() / 0.002));
      for (int i = 1; i <= n; ++i) out.push_back({at + (to - at) * i / n, hand.orientation});
      at = to;
    }
    return out;
  };
  const Eigen::Vector3d down(0.0, 0.0, -0.05), left(0.0, 0.18, 0.0);
  const std::vector<Pose> press = path({hand.position + down});
  EXPECT_FALSE(robot.arm().rehearse(press, stops(press), dt, 0.5, carrying).strike.has_value());
  const std::vector<Pose> over_and_down = path({hand.position + left, hand.position + left + down});
  const RehearsalResult carried = robot.arm().rehearse(over_and_down, stops(over_and_down), dt, 0.5, carrying);
  ASSERT_TRUE(carried.strike.has_value());
  EXPECT_EQ(carried.strike->by, white);
  EXPECT_EQ(carried.strike->body, model.bodyId("tablem")) << model.bodyName(carried.strike->body);
  // with only the arm's strikes counted once the cup is in the hand, the cup pressed into the
  // middle part is no strike, and the hand pressed into the covered bottle still is, by the arm
  RehearsalScene arm_only = carrying;
  arm_only.carried_strikes = false;
  EXPECT_FALSE(robot.arm().rehearse(over_and_down, stops(over_and_down), dt, 0.5, arm_only).strike.has_value());
  const RehearsalResult arm_struck = robot.arm().rehearse(into, into_stops, dt, 0.5, arm_only);
  ASSERT_TRUE(arm_struck.strike.has_value());
  EXPECT_TRUE(robot.arm().isRobotBody(arm_struck.strike->by)) << model.bodyName(arm_struck.strike->by);
  // the same way with the cup left where it stands: the arm alone passes over everything
  EXPECT_FALSE(robot.arm().rehearse(over_and_down, stops(over_and_down), dt, 0.5, scene).strike.has_value());
  EXPECT_NEAR(world.bodyPose(white).position.y(), -0.18, 1e-3) << "the rehearsal moves nothing in the scene";
}

// A joint-space detour can end with the shoulder bent back (A2 < 0): in the pouring sequences
// a stored unstack-cup whose wrist turn met A7's limit detoured so, and the arm stayed bent back
// for the next four actions until a side pick ran A1 into its limit and the forearm struck the
// bottle. Robot::returnToRestPosture brings an empty hand back to the rest posture in joint
// space when that path is free, and leaves the arm as it is when it is not.
TEST_F(Controller, AnEmptyHandWithTheShoulderBentBackReturnsToTheRestPostureWhenThePathIsFree) {
  const JointVector bent{-2.16, -1.01, 1.84, -1.40, 0.97, 1.44, 0.10};  // where that detour ended
  {
    testing::RestingCell cell("stacking");
    auto& [model, world, robot] = cell;
    EXPECT_FALSE(robot.shoulderBentBack(world));
    EXPECT_FALSE(robot.returnToRestPosture(world)) << "an arm on its usual branch has nothing to return from";
    setArmConfiguration(world, robot.arm().layout(), bent);
    robot.arm().holdCurrent(world);
    ASSERT_TRUE(robot.shoulderBentBack(world));
    const Pose white = world.bodyPose("whiteB");
    EXPECT_TRUE(robot.returnToRestPosture(world));
    EXPECT_FALSE(robot.shoulderBentBack(world));
    const ArmLayout& arm = robot.arm().layout();
    for (int i = 0; i < kArmJoints; ++i)
      EXPECT_NEAR(world.raw()->qpos[arm.qpos[i]], robot.arm().config().posture[i], 0.02) << "A" << i + 1;
    EXPECT_LT((world.bodyPose("whiteB").position - white.position).norm(), 1e-3);
  }
  {
    // a box where the rest posture's wrist would be (10 cm above the pads of the hand pointing
    // down): the way is not free, nothing moves
    testing::RestingCell cell("stacking");
    auto& [model, world, robot] = cell;
    const Pose rest_hand = robot.arm().tcpPose(world);
    setArmConfiguration(world, robot.arm().layout(), bent);
    robot.arm().holdCurrent(world);
    world.setBodyPose("whiteB", Pose{rest_hand.position + Eigen::Vector3d(0.0, 0.0, 0.10), Eigen::Quaterniond::Identity()});
    const Pose bent_hand = robot.arm().tcpPose(world);
    EXPECT_FALSE(robot.returnToRestPosture(world));
    EXPECT_TRUE(robot.shoulderBentBack(world));
    EXPECT_EQ(robot.arm().status(), MotionStatus::Reached);
    EXPECT_LT((robot.arm().target().position - bent_hand.position).norm(), 1e-9) << "the arm was given somewhere to go";
  }
}

// The spherical wrist reaches every hand orientation two ways (A5 and A7 half a turn round, A6
// negated), and stored motions that pass through A7's far range leave the arm on the flipped
// branch. In pouring run 0, problem 12, a stored side pick demonstrated from near the rest
// posture was replayed from the flipped wrist (A5 -2.17, A6 -1.38, A7 2.58) at the same hand
// pose, and ran A2 into its limit before the fingers reached the cup. The configuration below
// is where a stored stack-cup there began. RestReturn::OffRestBranch also brings such an arm
// back; RestReturn::Always brings back any empty-handed arm off its rest posture.
TEST_F(Controller, AnEmptyHandOnTheFlippedWristReturnsToTheRestPostureWhenAskedTo) {
  const JointVector flipped{0.30, 0.76, -0.97, -1.47, -2.50, -1.25, -0.04};
  testing::RestingCell cell("pouring");
  // named references, not structured bindings: clang 14 (the sanitizer build) cannot capture those
  World& world = cell.world;
  Robot& robot = cell.robot;
  const ArmLayout& arm = robot.arm().layout();
  const auto at_rest = [&] {
    double off = 0.0;
    for (int i = 0; i < kArmJoints; ++i)
      off = std::max(off, std::abs(world.raw()->qpos[arm.qpos[i]] - robot.arm().config().posture[i]));
    return off;
  };
  EXPECT_FALSE(robot.wristFlipped(world));
  setArmConfiguration(world, arm, flipped);
  robot.arm().holdCurrent(world);
  ASSERT_TRUE(robot.wristFlipped(world));
  ASSERT_FALSE(robot.shoulderBentBack(world));
  EXPECT_FALSE(robot.returnToRestPosture(world, Robot::RestReturn::ShoulderBentBack)) << "the shoulder is not bent back";
  EXPECT_FALSE(robot.returnToRestPosture(world, Robot::RestReturn::Never));
  EXPECT_GT(at_rest(), 2.0);
  EXPECT_TRUE(robot.returnToRestPosture(world, Robot::RestReturn::OffRestBranch));
  EXPECT_FALSE(robot.wristFlipped(world));
  EXPECT_LT(at_rest(), 0.02);

  // on the usual branch, a quarter turn of the base off rest: only Always brings it back
  JointVector turned = robot.arm().config().posture;
  turned[0] += 0.4;
  setArmConfiguration(world, arm, turned);
  robot.arm().holdCurrent(world);
  EXPECT_FALSE(robot.returnToRestPosture(world, Robot::RestReturn::OffRestBranch));
  EXPECT_NEAR(at_rest(), 0.4, 1e-6);
  EXPECT_TRUE(robot.returnToRestPosture(world, Robot::RestReturn::Always));
  EXPECT_LT(at_rest(), 0.02);
}

}  // namespace
}  // namespace octamp::sim
