// The Cartesian controller reaches random reachable poses within 5 mm and 2 degrees, and says
// when a target is out of reach or the arm is blocked.

#include <algorithm>
#include <numbers>
#include <random>

#include "sim/control/robot.hpp"
#include "tests/sim/sim_test_support.hpp"

namespace octamp::sim {
namespace {

using Controller = testing::MujocoWarningsFail;

TEST_F(Controller, ReachesRandomReachablePosesWithin5mmAnd2Degrees) {
  const Model model = Model::scene("stacking");
  World world(model);
  Robot robot(model);
  const JointVector home = robot.arm().config().posture;
  setArmConfiguration(world, robot.arm().layout(), home);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int tried = 0;
  int reached = 0;
  while (tried < 25) {
    // reachable by construction: the pose of a random configuration around the working posture,
    // kept above the boxes so the hand meets nothing on the way
    JointVector q = home;
    const ArmLayout& arm = robot.arm().layout();
    for (int i = 0; i < kArmJoints; ++i) {
      // inside the limits by more than the controller's own safety margin
      q[i] = std::clamp(q[i] + 0.6 * unit(rng), arm.lower[i] + 0.05, arm.upper[i] - 0.05);
    }
    const Pose target = robot.arm().forwardKinematics(q);
    if (target.position.z() < 0.85 || target.position.x() < 0.3) continue;
    ++tried;
    const MotionResult r = robot.moveTo(world, target, 10.0);
    const Pose actual = robot.arm().tcpPose(world);
    const double position_error = (actual.position - target.position).norm();
    const double angle_error = actual.orientation.angularDistance(target.orientation);
    EXPECT_EQ(r.status, MotionStatus::Reached) << "pose " << tried << ": " << toString(r.status);
    EXPECT_LT(position_error, 0.005) << "pose " << tried;
    EXPECT_LT(angle_error, 2.0 * std::numbers::pi / 180.0) << "pose " << tried;
    reached += r.status == MotionStatus::Reached ? 1 : 0;
  }
  EXPECT_EQ(reached, tried);
}

TEST_F(Controller, ReachesATargetGivenInAnObjectsFrame) {
  const Model model = Model::scene("stacking");
  World world(model);
  Robot robot(model);
  setArmConfiguration(world, robot.arm().layout(), robot.arm().config().posture);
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
  const Model model = Model::scene("stacking");
  World world(model);
  Robot robot(model);
  setArmConfiguration(world, robot.arm().layout(), robot.arm().config().posture);
  const Pose far{Eigen::Vector3d(1.6, 0.0, 1.0), robot.arm().tcpPose(world).orientation};
  const MotionResult r = robot.moveTo(world, far, 15.0);
  EXPECT_EQ(r.status, MotionStatus::NotReachable) << toString(r.status);
}

TEST_F(Controller, ReportsPushingIntoTheTableAsBlocked) {
  const Model model = Model::scene("stacking");
  World world(model);
  Robot robot(model);
  setArmConfiguration(world, robot.arm().layout(), robot.arm().config().posture);
  // between the boxes, 5 cm under the table top
  const Pose tcp = robot.arm().tcpPose(world);
  const Pose into{Eigen::Vector3d(0.55, 0.09, 0.65), tcp.orientation};
  const MotionResult r = robot.moveTo(world, into, 10.0);
  EXPECT_EQ(r.status, MotionStatus::Blocked) << toString(r.status);
  // and it recovers: a free target is reached again afterwards
  const MotionResult back = robot.moveTo(world, tcp, 10.0);
  EXPECT_EQ(back.status, MotionStatus::Reached) << toString(back.status);
}

TEST_F(Controller, KeepsJointsInsideTheirLimits) {
  const Model model = Model::scene("stacking");
  World world(model);
  Robot robot(model);
  setArmConfiguration(world, robot.arm().layout(), robot.arm().config().posture);
  const ArmLayout& arm = robot.arm().layout();
  double margin = 1.0;
  robot.setObserver([&](const World& w) {
    for (int i = 0; i < kArmJoints; ++i) {
      const double q = w.raw()->qpos[arm.qpos[i]];
      margin = std::min({margin, q - arm.lower[i], arm.upper[i] - q});
    }
  });
  // a target behind the robot drives joints towards their limits
  (void)robot.moveTo(world, {Eigen::Vector3d(-0.5, 0.3, 1.2), robot.arm().tcpPose(world).orientation}, 6.0);
  EXPECT_GT(margin, 0.0);
}

}  // namespace
}  // namespace octamp::sim
