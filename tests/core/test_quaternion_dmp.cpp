// Orientation DMP: reproduction, new goal orientations, unit norm of every sample.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/motion/quaternion_dmp.hpp"
#include "learning_fixtures.hpp"

namespace octamp::motion {
namespace {

constexpr double kDt = 0.002;

class QuaternionDmpTest : public ::testing::Test {
 protected:
  testing::ShapedDemo demo = testing::make_shaped_demo({0.15, 0.0, 0.1}, {0.0, 0.05, 0.12}, 2.0, 500.0, 0.05, 1.2);
  std::vector<Eigen::Quaterniond> orientations = testing::orientations_of(demo.poses);
  QuaternionDmp dmp = QuaternionDmp::fit(demo.times, orientations);
};

TEST_F(QuaternionDmpTest, ReproducesDemonstratedRotation) {
  const auto rollout = dmp.rollout(kDt);
  ASSERT_EQ(rollout.size(), orientations.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < rollout.size(); ++i) {
    const double a = geometry::angle_between(rollout[i], orientations[i]);
    sum += a * a;
  }
  EXPECT_LT(std::sqrt(sum / rollout.size()), 5e-3);  // rad, about 0.3°
}

TEST_F(QuaternionDmpTest, EverySampleStaysUnit) {
  const Eigen::Quaterniond far_goal(Eigen::AngleAxisd(2.5, Eigen::Vector3d(0.2, 1.0, -0.4).normalized()));
  for (const auto& q : dmp.rollout(dmp.demo_start(), far_goal, 3.0, kDt, 3.0))
    ASSERT_NEAR(q.norm(), 1.0, 1e-12);
}

TEST_F(QuaternionDmpTest, ReachesNewGoalOrientations) {
  for (double angle : {0.3, 1.0, 2.0}) {
    const Eigen::Quaterniond goal =
        dmp.demo_goal() * Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d(1, 0, 1).normalized()));
    const auto rollout = dmp.rollout(dmp.demo_start(), goal, dmp.demo_duration(), kDt, dmp.demo_duration());
    EXPECT_LT(geometry::angle_between(rollout.back(), goal), 2e-3) << "angle " << angle;
  }
}

TEST_F(QuaternionDmpTest, FitIsRobustToSensorNoise) {
  // about 0.3° of orientation noise on every sample
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 5e-3);
  auto noisy = orientations;
  for (auto& q : noisy)
    q = geometry::quaternion_from_rotation_vector(Eigen::Vector3d(noise(rng), noise(rng), noise(rng))) * q;
  const auto error = [&](const QuaternionDmp& d) {
    const auto r = d.rollout(orientations.front(), orientations.back(), d.demo_duration(), kDt, d.demo_duration());
    double sum = 0.0;
    for (std::size_t i = 0; i < r.size(); ++i) sum += std::pow(geometry::angle_between(r[i], orientations[i]), 2);
    return std::sqrt(sum / r.size());
  };
  const double smoothed = error(QuaternionDmp::fit(demo.times, noisy));
  const double raw = error(QuaternionDmp::fit(demo.times, noisy, DmpConfig{}, DerivativeOptions{0.0}));
  EXPECT_LT(smoothed, 1e-2);
  EXPECT_GT(raw, 3.0 * smoothed);
}

TEST(EstimateRotationKinematics, RecoversConstantAngularVelocity) {
  const Eigen::Vector3d omega(0.3, -0.5, 0.8);
  std::vector<double> t;
  std::vector<Eigen::Quaterniond> q;
  for (int i = 0; i <= 300; ++i) {
    t.push_back(0.002 * i);
    q.push_back(geometry::quaternion_from_rotation_vector(omega * t.back()));
  }
  const RotationKinematics k = estimate_rotation_kinematics(t, q);
  for (std::size_t i = 0; i < t.size(); i += 30) {
    EXPECT_LT((k.velocity[i] - omega).norm(), 1e-6);
    EXPECT_LT(k.acceleration[i].norm(), 1e-4);
    EXPECT_LT(geometry::angle_between(k.value[i], q[i]), 1e-9);
  }
}

TEST_F(QuaternionDmpTest, AcceptsSignFlippedSamples) {
  // q and −q are one rotation; a demonstration recorded with sign jumps must fit the same
  auto flipped = orientations;
  for (std::size_t i = 0; i < flipped.size(); i += 7) flipped[i].coeffs() *= -1.0;
  const QuaternionDmp other = QuaternionDmp::fit(demo.times, flipped);
  const auto a = dmp.rollout(kDt);
  const auto b = other.rollout(kDt);
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, geometry::angle_between(a[i], b[i]));
  EXPECT_LT(worst, 1e-9);
}

}  // namespace
}  // namespace octamp::motion
