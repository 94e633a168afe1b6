// The monitor's account of a failure names what struck what: the robot's link, or the object
// in the hand, and the force; an object the action itself brings the held one onto is no strike.
#include <gtest/gtest.h>

#include "sim/control/scripted.hpp"
#include "sim/grasp/held_object.hpp"
#include "sim/execution/physical_monitor.hpp"

namespace {

using namespace octamp;
using namespace octamp::sim;

const TaskScene& stacking() {
  static const TaskScene scene(scenario::load_task_scenario("stacking", OCTAMP_SOURCE_DIR));
  return scene;
}

/// The white box on the left part, the blue one on the middle part, the green one on the
/// right; then the white box picked from above.
struct Picked {
  World world{stacking().model()};
  Robot robot{stacking().model()};
  Picked() {
    const auto put = [&](const std::string& body, const std::string& part) {
      const AlignedBox box = world.localBoundingBox(world.model().bodyId(body));
      const Eigen::Vector2d c = stacking().partRegion(part).region.center();
      world.setBodyPose(body, {Eigen::Vector3d(c.x(), c.y(), stacking().partTop(part) + 0.5 * box.sizes().z() + 0.001),
                               Eigen::Quaterniond::Identity()});
    };
    setArmConfiguration(world, robot.arm().layout(), robot.arm().config().posture);
    put("whiteB", "tablel");
    put("blueB", "tablem");
    put("greenB", "tabler");
    robot.wait(world, 0.5);
  }
};

/// Carries the held box level, at the height it was lifted to less its lift, into the blue box.
void driveInto(Picked& p, PhysicalMonitor& monitor) {
  p.robot.setObserver([&](const World& w) { monitor.sample(w); });
  const Pose hand = p.robot.arm().tcpPose(p.world);
  const Eigen::Vector3d blue = p.world.bodyPose("blueB").position;
  (void)p.robot.moveTo(p.world, {Eigen::Vector3d(blue.x(), blue.y(), blue.z() + 0.01), hand.orientation}, 3.0);
  (void)p.robot.moveTo(p.world, {Eigen::Vector3d(blue.x(), blue.y(), blue.z() + 0.01), hand.orientation}, 0.5);
  p.robot.setObserver({});
}

}  // namespace

TEST(PhysicalMonitor, NamesTheHeldObjectThatStruckAnother) {
  Picked p;
  const ScriptResult picked = pickFromTop(p.world, p.robot, "whiteB");
  ASSERT_TRUE(picked.ok) << "pick: " << picked.failure;
  ASSERT_EQ(p.robot.gripper().graspedBody(p.world), p.world.model().bodyId("whiteB"));
  PhysicalMonitor monitor(stacking(), p.robot);
  monitor.begin(p.world, "whiteb", {"tablem"});
  driveInto(p, monitor);
  const std::string said = monitor.explain(p.world);
  EXPECT_NE(said.find("the held whiteb struck blueb (peak "), std::string::npos) << said;
  EXPECT_EQ(said.find("struck whiteb"), std::string::npos) << "the held box is no object struck: " << said;
}

TEST(PhysicalMonitor, TheObjectAnActionSetsTheHeldOneOnIsNoStrike) {
  Picked p;
  const ScriptResult picked = pickFromTop(p.world, p.robot, "whiteB");
  ASSERT_TRUE(picked.ok) << "pick: " << picked.failure;
  PhysicalMonitor monitor(stacking(), p.robot);
  // place-top whiteb blueb: the white box meeting the blue one is the action
  monitor.begin(p.world, "whiteb", {"whiteb", "blueb"});
  driveInto(p, monitor);
  const std::string said = monitor.explain(p.world);
  EXPECT_EQ(said.find("the held whiteb struck blueb"), std::string::npos) << said;
}

TEST(HeldObject, IsSupportedOnceItRestsOnThePartNotWhileCarried) {
  Picked p;
  const ScriptResult picked = pickFromTop(p.world, p.robot, "whiteB");
  ASSERT_TRUE(picked.ok) << "pick: " << picked.failure;
  EXPECT_FALSE(heldObjectIsSupported(p.robot, p.world)) << "lifted clear of the part";
  // lowered back until the box stands on the part, the hand commanded 5 mm lower still
  const Pose hand = p.robot.arm().tcpPose(p.world);
  const double box_bottom = p.world.worldBoundingBox(p.world.model().bodyId("whiteB")).min().z();
  const double down = box_bottom - stacking().partTop("tablel") + 0.005;
  (void)p.robot.moveTo(p.world, {hand.position - Eigen::Vector3d(0, 0, down), hand.orientation}, 4.0);
  ASSERT_EQ(p.robot.gripper().graspedBody(p.world), p.world.model().bodyId("whiteB"));
  EXPECT_TRUE(heldObjectIsSupported(p.robot, p.world));
  // nothing in the hand: nothing supported
  p.robot.release(p.world);
  p.robot.wait(p.world, 0.5);
  EXPECT_FALSE(heldObjectIsSupported(p.robot, p.world));
}
