// Pose algebra and frame changes: the base of every object-frame motion.
#include <gtest/gtest.h>

#include <random>

#include "core/geometry/pose.hpp"

namespace octamp {
namespace {

Pose random_pose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return Pose::from({u(rng), u(rng), u(rng)}, Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)));
}

TEST(Pose, ComposeWithInverseIsIdentity) {
  std::mt19937 rng(7);
  for (int i = 0; i < 50; ++i) {
    const Pose a = random_pose(rng);
    const Pose e = a * a.inverse();
    EXPECT_LT(e.position.norm(), 1e-12);
    EXPECT_LT(geometry::angle_between(e.orientation, Eigen::Quaterniond::Identity()), 1e-7);
  }
}

TEST(Pose, ExpressInObjectFrameRoundTrips) {
  std::mt19937 rng(11);
  for (int i = 0; i < 50; ++i) {
    const Pose object = random_pose(rng);
    const Pose hand = random_pose(rng);
    const Pose local = geometry::express_in(object, hand);
    const Pose back = geometry::express_in_world(object, local);
    EXPECT_LT((back.position - hand.position).norm(), 1e-12);
    EXPECT_LT(geometry::angle_between(back.orientation, hand.orientation), 1e-7);
  }
}

TEST(Pose, TransformMatchesEigenIsometry) {
  std::mt19937 rng(3);
  const Pose a = random_pose(rng);
  Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
  iso.translate(a.position).rotate(a.orientation);
  const Eigen::Vector3d p(0.3, -0.2, 0.9);
  EXPECT_LT((a.transform(p) - iso * p).norm(), 1e-12);
}

TEST(RotationVector, InvertsQuaternionFromRotationVector) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.7, 1.7);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d r(u(rng), u(rng), u(rng));
    if (r.norm() >= 3.1) continue;
    EXPECT_LT((geometry::rotation_vector(geometry::quaternion_from_rotation_vector(r)) - r).norm(), 1e-12);
  }
  // q and −q are the same rotation and must give the same vector
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()));
  Eigen::Quaterniond minus_q = q;
  minus_q.coeffs() *= -1.0;
  EXPECT_LT((geometry::rotation_vector(q) - geometry::rotation_vector(minus_q)).norm(), 1e-12);
  EXPECT_NEAR(geometry::rotation_vector(q).norm(), 0.4, 1e-12);
}

TEST(RotationVector, AngleBetweenIsPreciseForTinyAngles) {
  const Eigen::Quaterniond a = Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond b(Eigen::AngleAxisd(1e-9, Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(geometry::angle_between(a, b), 1e-9, 1e-15);
}

}  // namespace
}  // namespace octamp
