// The gripper opens, closes, and detects a grasp only when both fingers touch the same object.

#include "sim/control/scripted.hpp"
#include "tests/sim/sim_test_support.hpp"

namespace octamp::sim {
namespace {

using GripperTest = testing::MujocoWarningsFail;

TEST_F(GripperTest, OpensWideEnoughForTheBottleAndClosesEmpty) {
  testing::RestingCell cell("stacking");
  auto& [model, world, robot] = cell;
  robot.release(world);
  EXPECT_GT(robot.gripper().width(world), 0.10);
  EXPECT_EQ(robot.grasp(world), -1);
  EXPECT_LT(robot.gripper().width(world), 1e-3);
}

TEST_F(GripperTest, DetectsAGraspedBoxAndHoldsItByFriction) {
  testing::RestingCell cell("stacking");
  auto& [model, world, robot] = cell;
  const ScriptResult r = pickFromTop(world, robot, "blueB");
  ASSERT_TRUE(r.ok) << r.failure;
  EXPECT_EQ(robot.gripper().graspedBody(world), model.bodyId("blueB"));
  EXPECT_NEAR(robot.gripper().width(world), 0.05, 0.002);  // squeezing a 5 cm box
  // no weld, no attachment: the box hangs in the pads, off the table
  EXPECT_EQ(model.raw()->neq, 0);
  EXPECT_FALSE(world.inContact(model.bodyId("blueB"), model.bodyId("tablem")));
  robot.release(world);
  robot.wait(world, 1.0);
  EXPECT_EQ(robot.gripper().graspedBody(world), -1);
  EXPECT_TRUE(world.inContact(model.bodyId("blueB"), model.bodyId("tablem")));  // it fell back
}

}  // namespace
}  // namespace octamp::sim
