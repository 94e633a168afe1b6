// Turning a stored roll about the tool axis the other way round: the same end pose, the tool
// axis where it was at every sample, the roll mirrored (or stretched to reach the same end).
#include <gtest/gtest.h>

#include <cmath>

#include "core/motion/roll_reversal.hpp"

namespace octamp::motion {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Quaterniond about(const Eigen::Vector3d& axis, double a) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(a, axis.normalized()));
}

// a side-held hand (tool axis horizontal) rolling by `roll` about its tool axis over 2 s, while
// its tool axis swings by up to `swing` about the world's vertical and it rises 10 cm
Trajectory rolling(double roll, double swing = 0.0, int samples = 201) {
  const Eigen::Quaterniond start = about(Eigen::Vector3d::UnitY(), kPi / 2.0) * about(Eigen::Vector3d::UnitZ(), 0.3);
  Trajectory path;
  for (int i = 0; i < samples; ++i) {
    const double s = static_cast<double>(i) / (samples - 1);
    const Eigen::Quaterniond q = about(Eigen::Vector3d::UnitZ(), swing * std::sin(kPi * s)) * start *
                                 about(Eigen::Vector3d::UnitZ(), roll * s);
    path.push_back({2.0 * s, Pose::from(Eigen::Vector3d(0.5, 0.1, 0.8 + 0.1 * s), q)});
  }
  return path;
}

double tool_roll_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Quaterniond r = a.conjugate() * b;
  return 2.0 * std::atan2(r.z(), r.w());
}

TEST(RollReversal, TheRollIsFollowedPastAHalfTurnWithoutWrapping) {
  EXPECT_NEAR(total_roll(rolling(kPi)), kPi, 1e-9);
  EXPECT_NEAR(total_roll(rolling(-kPi)), -kPi, 1e-9);
  EXPECT_NEAR(total_roll(rolling(1.5 * kPi)), 1.5 * kPi, 1e-9);
  EXPECT_NEAR(total_roll(rolling(-2.5 * kPi)), -2.5 * kPi, 1e-9);
  EXPECT_NEAR(total_roll(rolling(0.4, 0.5)), 0.4, 1e-9);
  EXPECT_EQ(total_roll({}), 0.0);
}

TEST(RollReversal, AHalfTurnGoesTheOtherWayToTheSameEndPose) {
  const Trajectory path = rolling(kPi);
  const Trajectory other = roll_the_other_way(path, 2.0);
  ASSERT_EQ(other.size(), path.size());
  EXPECT_NEAR(total_roll(other), -kPi, 1e-9);
  EXPECT_LT(path.back().pose.orientation.angularDistance(other.back().pose.orientation), 1e-9);
  EXPECT_LT(path.front().pose.orientation.angularDistance(other.front().pose.orientation), 1e-12);
  // half way round it is a quarter turn the other way
  const std::size_t mid = path.size() / 2;
  EXPECT_NEAR(tool_roll_between(path.front().pose.orientation, other[mid].pose.orientation), -kPi / 2.0, 1e-9);
  for (std::size_t i = 0; i < path.size(); ++i) {
    EXPECT_EQ(other[i].time, path[i].time);
    EXPECT_EQ(other[i].pose.position, path[i].pose.position);
  }
}

TEST(RollReversal, AnUnequalTurnIsStretchedToTheSameEnd) {
  const Trajectory path = rolling(-0.8 * kPi);
  const Trajectory other = roll_the_other_way(path, 2.0);
  EXPECT_NEAR(total_roll(other), 1.2 * kPi, 1e-9);
  EXPECT_LT(path.back().pose.orientation.angularDistance(other.back().pose.orientation), 1e-9);
}

TEST(RollReversal, TheToolAxisSwingsAsItDidAtEverySample) {
  const Trajectory path = rolling(kPi, 0.6);
  const Trajectory other = roll_the_other_way(path, 2.0);
  EXPECT_NEAR(total_roll(other), -kPi, 1e-9);
  double largest_difference = 0.0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Eigen::Vector3d a = path[i].pose.orientation * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d b = other[i].pose.orientation * Eigen::Vector3d::UnitZ();
    EXPECT_LT((a - b).norm(), 1e-9) << "sample " << i;
    largest_difference = std::max(largest_difference, path[i].pose.orientation.angularDistance(other[i].pose.orientation));
  }
  // and yet the hand is turned differently on the way (by up to a full turn at the middle)
  EXPECT_GT(largest_difference, 3.0);
  EXPECT_LT(path.back().pose.orientation.angularDistance(other.back().pose.orientation), 1e-9);
}

TEST(RollReversal, ASmallRollIsLeftAlone) {
  const Trajectory path = rolling(1.0, 0.3);
  const Trajectory other = roll_the_other_way(path, 2.0);
  for (std::size_t i = 0; i < path.size(); ++i)
    EXPECT_EQ(other[i].pose.orientation.coeffs(), path[i].pose.orientation.coeffs());
  EXPECT_TRUE(roll_the_other_way({}, 2.0).empty());
}

}  // namespace
}  // namespace octamp::motion
