// The MJCF arm agrees with models/robot/lwr4.urdf, the single source of truth: forward
// kinematics to 1e-9 m over 1000 random configurations, and the same limits, axes and masses.

#include <numbers>
#include <random>

#include "core/installation/data_location.hpp"
#include "sim/assets/urdf_kinematics.hpp"
#include "sim/control/arm_layout.hpp"
#include "sim/world/world.hpp"
#include "tests/sim/sim_test_support.hpp"

namespace octamp::sim {
namespace {

using Kinematics = testing::MujocoWarningsFail;

std::filesystem::path urdfPath() { return octamp::installation::data_dir() / "models" / "robot" / "lwr4.urdf"; }

Eigen::Isometry3d frameOf(const mjtNum* pos, const mjtNum* mat) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i) {
    t.translation()[i] = pos[i];
    for (int j = 0; j < 3; ++j) t.linear()(i, j) = mat[3 * i + j];
  }
  return t;
}

TEST_F(Kinematics, UrdfHasTheLwrChainWithPublishedLimits) {
  const UrdfChain chain(urdfPath(), "lwr_base", "lwr_flange");
  ASSERT_EQ(chain.dof(), 7);
  const double deg = std::numbers::pi / 180.0;
  int k = 0;
  for (const UrdfJoint& j : chain.joints()) {
    if (!j.revolute) continue;
    const double limit = (k % 2 == 0) ? 170.0 * deg : 120.0 * deg;  // A1,3,5,7 and A2,4,6
    EXPECT_NEAR(j.upper, limit, 1e-9) << j.name;
    EXPECT_NEAR(j.lower, -limit, 1e-9) << j.name;
    ++k;
  }
  // DH lengths: base to shoulder 0.31, upper arm 0.40, forearm 0.39, flange 0.078
  const Eigen::Vector3d stretched = chain.forward(std::vector<double>(7, 0.0)).translation();
  EXPECT_NEAR(stretched.z(), 0.31 + 0.40 + 0.39 + 0.078, 1e-12);
}

TEST_F(Kinematics, MjcfForwardKinematicsMatchesUrdfTo1e9Over1000Configurations) {
  const UrdfChain chain(urdfPath(), "lwr_base", "lwr_flange");
  const Model model = Model::scene("stacking");
  World world(model);
  const ArmLayout arm = ArmLayout::find(model);
  const mjModel* m = model.raw();
  mjData* d = world.rawMutable();
  std::mt19937_64 rng(2026);
  double worst_position = 0.0;
  double worst_rotation = 0.0;
  for (int n = 0; n < 1000; ++n) {
    std::vector<double> q(7);
    for (int i = 0; i < 7; ++i) {
      q[static_cast<std::size_t>(i)] = std::uniform_real_distribution<double>(arm.lower[i], arm.upper[i])(rng);
      d->qpos[arm.qpos[i]] = q[static_cast<std::size_t>(i)];
    }
    mj_kinematics(m, d);
    const int b = arm.base_body;
    const int s = arm.flange_site;
    const Eigen::Isometry3d world_T_base = frameOf(d->xpos + 3 * b, d->xmat + 9 * b);
    const Eigen::Isometry3d world_T_flange = frameOf(d->site_xpos + 3 * s, d->site_xmat + 9 * s);
    const Eigen::Isometry3d mjcf = world_T_base.inverse() * world_T_flange;
    const Eigen::Isometry3d urdf = chain.forward(q);
    worst_position = std::max(worst_position, (mjcf.translation() - urdf.translation()).norm());
    worst_rotation = std::max(worst_rotation, (mjcf.linear() - urdf.linear()).norm());
  }
  EXPECT_LT(worst_position, 1e-9);
  EXPECT_LT(worst_rotation, 1e-9);
}

TEST_F(Kinematics, MjcfLimitsAndMassesAreTheUrdfs) {
  const UrdfChain chain(urdfPath(), "lwr_base", "lwr_flange");
  const Model model = Model::scene("stacking");
  const ArmLayout arm = ArmLayout::find(model);
  int k = 0;
  for (const UrdfJoint& j : chain.joints()) {
    if (!j.revolute) continue;
    EXPECT_NEAR(arm.lower[k], j.lower, 1e-9) << j.name;
    EXPECT_NEAR(arm.upper[k], j.upper, 1e-9) << j.name;
    ++k;
  }
  const std::vector<std::pair<const char*, double>> masses{{"lwr_base", 2.0},  {"lwr_link1", 2.7}, {"lwr_link2", 2.7},
                                                           {"lwr_link3", 2.5}, {"lwr_link4", 2.5}, {"lwr_link5", 1.7},
                                                           {"lwr_link6", 1.6}, {"lwr_link7", 0.3}};
  for (const auto& [link, mass] : masses) {
    EXPECT_NEAR(model.raw()->body_mass[model.bodyId(link)], mass, 1e-9) << link;
  }
}

TEST(UrdfErrors, AMissingFileOrLinkIsNamed) {
  EXPECT_THROW(UrdfChain("/nonexistent.urdf", "a", "b"), UrdfError);
  try {
    const UrdfChain chain(urdfPath(), "lwr_base", "no_such_link");
    FAIL() << "no exception";
  } catch (const UrdfError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_link"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace octamp::sim
