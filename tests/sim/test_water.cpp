// Water beads stay in an upright bottle for 10 s and most of them pour into an upright cup when
// the robot tilts the bottle over it.

#include <numbers>

#include "sim/control/scripted.hpp"
#include "sim/world/water.hpp"
#include "tests/sim/sim_test_support.hpp"

namespace octamp::sim {
namespace {

using WaterTest = testing::MujocoWarningsFail;

TEST_F(WaterTest, UprightBottleKeepsItsWaterFor10Seconds) {
  testing::RestingCell cell("pouring");
  auto& [model, world, robot] = cell;
  const Water water(model);
  ASSERT_GE(water.count(), 20);
  EXPECT_EQ(water.countInside(world, "bottle"), water.count());
  robot.wait(world, 10.0);
  EXPECT_EQ(water.countInside(world, "bottle"), water.count());
  EXPECT_EQ(water.countBelow(world, 0.69), 0);
}

TEST_F(WaterTest, FillPutsEveryBeadIntoTheContainer) {
  const Model model = Model::scene("pouring");
  World world(model);
  const Water water(model);
  world.setBodyPose("whiteC", {Eigen::Vector3d(0.55, 0.0, 0.7001), Eigen::Quaterniond::Identity()});
  water.fill(world, "whiteC");
  world.step(250);
  EXPECT_EQ(water.countInside(world, "whiteC"), water.count());
  EXPECT_EQ(water.countInside(world, "bottle"), 0);
}

TEST_F(WaterTest, TiltedBottlePoursMostOfItIntoAnUprightCup) {
  testing::RestingCell cell("pouring");
  auto& [model, world, robot] = cell;
  const Water water(model);
  // the red cup off the bottle, the white cup upright on the middle part
  world.setBodyPose("redC", {Eigen::Vector3d(0.46, -0.18, 0.7001), Eigen::Quaterniond::Identity()});
  world.setBodyPose("whiteC", {Eigen::Vector3d(0.55, 0.0, 0.7001), Eigen::Quaterniond::Identity()});
  robot.wait(world, 0.5);
  const ScriptResult pick = pickFromSide(world, robot, "bottle", -std::numbers::pi / 3.0, 0.10);
  ASSERT_TRUE(pick.ok) << pick.failure;
  EXPECT_EQ(water.countInside(world, "bottle"), water.count()) << "spilled while lifting";
  const ScriptResult pour = pourInto(world, robot, "whiteC");
  ASSERT_TRUE(pour.ok) << pour.failure;
  robot.wait(world, 1.0);
  const int in_cup = water.countInside(world, "whiteC");
  EXPECT_GE(in_cup, static_cast<int>(0.8 * water.count())) << in_cup << " of " << water.count();
  const Pose cup = world.bodyPose("whiteC");
  EXPECT_GT((cup.orientation * Eigen::Vector3d::UnitZ()).z(), 0.99) << "the cup was knocked over";
}

}  // namespace
}  // namespace octamp::sim
