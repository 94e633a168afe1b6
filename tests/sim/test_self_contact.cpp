// The arm collides with itself: links that are not neighbours meet when the arm folds onto
// itself, and the controller's working range keeps its postures clear of that.

#include <algorithm>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "sim/control/robot.hpp"
#include "tests/sim/sim_test_support.hpp"

namespace octamp::sim {
namespace {

using SelfContact = testing::MujocoWarningsFail;

/// True when `body` is the arm's base or hangs below it (links, gripper, fingers).
bool onRobot(const Model& model, int body) {
  const int base = model.bodyId("lwr_base");
  for (int b = body; b > 0; b = model.raw()->body_parentid[b]) {
    if (b == base) return true;
  }
  return false;
}

/// The robot's own contacts in the current state, as "bodyA-bodyB" names.
std::vector<std::string> selfContacts(const World& world) {
  const Model& model = world.model();
  std::vector<std::string> out;
  for (const Contact& c : world.contacts()) {
    if (onRobot(model, c.body1) && onRobot(model, c.body2)) {
      out.push_back(std::string(model.name(mjOBJ_BODY, c.body1)) + "-" + model.name(mjOBJ_BODY, c.body2));
    }
  }
  return out;
}

TEST_F(SelfContact, TheRestPostureTouchesNothingOfItsOwn) {
  for (const std::string scene : {"stacking", "pouring"}) {
    testing::RestingCell cell(scene);
    auto& [model, world, robot] = cell;
    EXPECT_TRUE(selfContacts(world).empty()) << scene << ": " << ::testing::PrintToString(selfContacts(world));
  }
}

TEST_F(SelfContact, AWristFoldedPastTheWorkingRangeMeetsTheForearm) {
  // With self-collision off (as before) the flange passed through link 5 without a contact.
  const Model model = Model::scene("stacking");
  World world(model);
  Robot robot(model);
  JointVector q{};
  q[5] = 2.0;  // A6 at 115 degrees, inside its mechanical limit of 120
  setArmConfiguration(world, robot.arm().layout(), q);
  const std::vector<std::string> folded = selfContacts(world);
  EXPECT_NE(std::find(folded.begin(), folded.end(), "lwr_link5-lwr_link7"), folded.end())
      << ::testing::PrintToString(folded);
  q[5] = robot.arm().config().self_contact_range[5];
  setArmConfiguration(world, robot.arm().layout(), q);
  EXPECT_TRUE(selfContacts(world).empty()) << ::testing::PrintToString(selfContacts(world));
}

TEST_F(SelfContact, RandomPosturesInsideTheWorkingRangeAreFree) {
  // 2000 uniform postures within the mechanical limits narrowed by the controller's
  // self_contact_range: none has the arm touching itself (over the full A6 range about 13 % do: 266 of 2000 in a trial run).
  const Model model = Model::scene("stacking");
  World world(model);
  Robot robot(model);
  const ArmLayout& arm = robot.arm().layout();
  const ControllerConfig& config = robot.arm().config();
  std::mt19937_64 rng(11);
  int touching = 0;
  std::string example;
  for (int n = 0; n < 2000; ++n) {
    JointVector q{};
    for (int i = 0; i < kArmJoints; ++i) {
      std::uniform_real_distribution<double> u(std::max(arm.lower[i], -config.self_contact_range[i]),
                                               std::min(arm.upper[i], config.self_contact_range[i]));
      q[i] = u(rng);
    }
    setArmConfiguration(world, arm, q);
    const std::vector<std::string> found = selfContacts(world);
    if (!found.empty()) {
      ++touching;
      example = found.front();
    }
  }
  EXPECT_EQ(touching, 0) << "e.g. " << example;
}

}  // namespace
}  // namespace octamp::sim
