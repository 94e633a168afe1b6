// The target frame of a symmetric object (sim/scenario/target_frame.hpp) under the realiser's
// +-15 degree yaw jitter: taken nearest the table's x axis in both scenes, the frames of a cup
// jittered one way and then the other lie almost a whole symmetry step apart; taken nearest the
// demonstration's frame, at most half a step.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/scenario/target_frame.hpp"
#include "tests/sim/sim_test_support.hpp"

namespace {

using namespace octamp;

const sim::TaskScene& scene(const std::string& task) {
  static const sim::TaskScene pouring(scenario::load_task_scenario("pouring", OCTAMP_SOURCE_DIR));
  static const sim::TaskScene stacking(scenario::load_task_scenario("stacking", OCTAMP_SOURCE_DIR));
  return task == "pouring" ? pouring : stacking;
}

double yawOf(const Pose& p) {
  const Eigen::Vector3d x = p.orientation * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

double degrees(double rad) { return rad * 180.0 / std::numbers::pi; }

// the angle between two yaws, in (-180, 180] degrees
double apart(double a, double b) { return degrees(std::remainder(a - b, 2.0 * std::numbers::pi)); }

struct Jittered {
  std::string task, object;
  double symmetry_deg;
};

// The parameter's object in its scene, turned about the vertical where it stands.
class TargetFrame : public ::testing::TestWithParam<Jittered> {
 protected:
  TargetFrame()
      : s_(scene(GetParam().task)),
        world_(s_.model()),
        body_(s_.model().bodyName(s_.objectBody(GetParam().object))),
        at_(world_.bodyPose(body_).position) {}

  void turnBy(double deg) {
    world_.setBodyPose(body_, Pose{at_, Eigen::Quaterniond(Eigen::AngleAxisd(deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()))});
    world_.forward();
  }

  const sim::TaskScene& s_;
  sim::World world_;
  std::string body_;
  Eigen::Vector3d at_;
};

TEST_P(TargetFrame, NearestTheDemonstrationsFrameItLiesWithinHalfASymmetryStepOfIt) {
  const auto& [task, object, symmetry] = GetParam();
  const sim::TaskScene& s = s_;
  sim::World& world = world_;
  EXPECT_DOUBLE_EQ(degrees(sim::yawSymmetry(s.spec().object(object).type)), symmetry);
  // the demonstration's scene: turned 14 degrees, the frame nearest the table's x
  turnBy(14.0);
  const double demonstrated = yawOf(sim::targetFrame(s, world, object));
  EXPECT_NEAR(degrees(demonstrated), 14.0, 1e-6);
  for (const double now : {-14.0, -7.0, 0.0, 7.0, 14.0}) {
    turnBy(now);
    const double plain = yawOf(sim::targetFrame(s, world, object));
    const double near = yawOf(sim::targetFrame(s, world, object, demonstrated));
    // both are frames of the object: its yaw up to its symmetry
    EXPECT_NEAR(std::remainder(degrees(near) - now, symmetry), 0.0, 1e-6) << now;
    EXPECT_NEAR(apart(plain, now * std::numbers::pi / 180.0), 0.0, 1e-6) << "nearest the table's x: the object's own turn";
    EXPECT_LE(std::abs(apart(near, demonstrated)), symmetry / 2.0 + 1e-6) << now;
    EXPECT_LE(std::abs(apart(near, demonstrated)), std::abs(apart(plain, demonstrated)) + 1e-6) << now;
  }
  // the case that fails a side pick of the 12-sided cup: -14 against +14 is 28 degrees as the
  // table's x has it, and 2 the other way round
  turnBy(-14.0);
  EXPECT_NEAR(std::abs(apart(yawOf(sim::targetFrame(s, world, object)), demonstrated)), 28.0, 1e-6);
  EXPECT_NEAR(std::abs(apart(yawOf(sim::targetFrame(s, world, object, demonstrated)), demonstrated)),
              symmetry == 30.0 ? 2.0 : 28.0, 1e-6);
  // a frame yaw of the robot base frame turns into the world's by the base's own yaw
  EXPECT_FALSE(sim::worldYaw(world, std::nullopt).has_value());
  EXPECT_NEAR(apart(*sim::worldYaw(world, 0.3), yawOf(sim::robotBase(world)) + 0.3), 0.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(SymmetricObjects, TargetFrame,
                         ::testing::Values(Jittered{"pouring", "whitec", 30.0}, Jittered{"stacking", "whiteb", 90.0}),
                         [](const ::testing::TestParamInfo<Jittered>& p) { return p.param.object; });

}  // namespace
