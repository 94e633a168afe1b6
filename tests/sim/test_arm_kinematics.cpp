// The controller's IK computes on a model of the robot alone: the same TCP poses and Jacobians
// as on the scene, to the bit, over random arm and finger positions in both scenes; and a scene
// whose robot is not that robot is computed on itself.

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "sim/control/arm_kinematics.hpp"
#include "sim/control/cartesian_controller.hpp"
#include "tests/sim/sim_test_support.hpp"

namespace octamp::sim {
namespace {

using ArmKinematicsTest = testing::MujocoWarningsFail;

// the scene's own computation, as the controller does it without the robot-only model
Pose onScene(const Model& model, mjData* d, const ArmLayout& l, const JointVector& q, const std::array<double, 2>& fingers,
             Eigen::Matrix<double, 6, kArmJoints>& j) {
  const mjModel* m = model.raw();
  for (int i = 0; i < kArmJoints; ++i) d->qpos[l.qpos[i]] = q[i];
  for (int f = 0; f < 2; ++f) d->qpos[l.finger_qpos[f]] = fingers[f];
  mj_kinematics(m, d);
  const Pose pose = tcpFromSite(d, l.tcp_site);
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jp(3, m->nv), jr(3, m->nv);
  mj_comPos(m, d);
  mj_jacSite(m, d, jp.data(), jr.data(), l.tcp_site);
  for (int i = 0; i < kArmJoints; ++i) {
    j.block<3, 1>(0, i) = jp.col(l.dof[i]);
    j.block<3, 1>(3, i) = jr.col(l.dof[i]);
  }
  return pose;
}

TEST_F(ArmKinematicsTest, TheScenesRobotGivesTheScenesNumbersToTheBit) {
  for (const std::string scene : {"stacking", "pouring"}) {
    const Model model = Model::scene(scene);
    const ArmLayout layout = ArmLayout::find(model);
    std::optional<ArmKinematics> arm = ArmKinematics::matching(model, layout);
    ASSERT_TRUE(arm.has_value()) << scene;
    MjDataPtr d(mj_makeData(model.raw()));
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int n = 0; n < 300; ++n) {
      JointVector q{};
      for (int i = 0; i < kArmJoints; ++i) q[i] = layout.lower[i] + unit(rng) * (layout.upper[i] - layout.lower[i]);
      const std::array<double, 2> fingers{unit(rng) * layout.finger_upper[0], unit(rng) * layout.finger_upper[1]};
      Eigen::Matrix<double, 6, kArmJoints> expected_j, j;
      const Pose expected = onScene(model, d.get(), layout, q, fingers, expected_j);
      arm->takeOtherJoints(d.get());
      const Pose got = arm->tcp(q, &j);
      ASSERT_EQ(got.position, expected.position) << scene << " sample " << n;
      ASSERT_EQ(got.orientation.coeffs(), expected.orientation.coeffs()) << scene << " sample " << n;
      ASSERT_EQ(j, expected_j) << scene << " sample " << n;
      EXPECT_EQ(arm->tcp(q, nullptr).position, expected.position);
    }
  }
}

// a seven-joint arm with the names the controller looks for, but not the LWR's numbers
std::string otherArm() {
  std::string bodies, closing;
  for (int i = 1; i <= 7; ++i) {
    bodies += "<body name=\"lwr_link" + std::to_string(i) + "\" pos=\"0 0 0.15\"><joint name=\"lwr_a" + std::to_string(i) +
              "\" axis=\"" + (i % 2 ? "0 0 1" : "0 1 0") + "\" range=\"-2.9 2.9\"/>"
              "<geom type=\"capsule\" size=\"0.04\" fromto=\"0 0 0 0 0 0.15\" mass=\"1\"/>";
    closing += "</body>";
  }
  std::string actuators;
  for (int i = 1; i <= 7; ++i) actuators += "<motor name=\"lwr_a" + std::to_string(i) + "\" joint=\"lwr_a" + std::to_string(i) + "\"/>";
  return "<mujoco><compiler angle=\"radian\" autolimits=\"true\"/><worldbody>"
         "<body name=\"lwr_base\" pos=\"0 0 0.5\"><geom type=\"cylinder\" size=\"0.06 0.05\" mass=\"2\"/>" +
         bodies +
         "<site name=\"lwr_flange\" pos=\"0 0 0.15\"/><body name=\"gripper\" pos=\"0 0 0.18\">"
         "<geom type=\"box\" size=\"0.04 0.04 0.02\" mass=\"0.5\"/><site name=\"tcp\" pos=\"0 0 0.1\"/>"
         "<body name=\"finger_l\"><joint name=\"finger_l\" type=\"slide\" axis=\"0 1 0\" range=\"0 0.05\"/>"
         "<geom type=\"box\" size=\"0.01 0.01 0.04\" mass=\"0.05\"/></body>"
         "<body name=\"finger_r\"><joint name=\"finger_r\" type=\"slide\" axis=\"0 -1 0\" range=\"0 0.05\"/>"
         "<geom type=\"box\" size=\"0.01 0.01 0.04\" mass=\"0.05\"/></body></body>" +
         closing + "</body></worldbody><actuator>" + actuators +
         "<motor name=\"finger_l\" joint=\"finger_l\"/><motor name=\"finger_r\" joint=\"finger_r\"/></actuator></mujoco>";
}

TEST_F(ArmKinematicsTest, AnotherRobotIsComputedOnItsOwnScene) {
  const Model model = Model::fromXmlString(otherArm(), "other_arm.xml");
  const ArmLayout layout = ArmLayout::find(model);
  EXPECT_FALSE(ArmKinematics::matching(model, layout).has_value());
  CartesianController controller(model);
  MjDataPtr d(mj_makeData(model.raw()));
  const JointVector q{0.3, -0.4, 0.5, 1.0, -0.2, 0.7, 0.1};
  Eigen::Matrix<double, 6, kArmJoints> j;
  const Pose expected = onScene(model, d.get(), layout, q, {0.0, 0.0}, j);
  EXPECT_EQ(controller.forwardKinematics(q).position, expected.position);
}

}  // namespace
}  // namespace octamp::sim
