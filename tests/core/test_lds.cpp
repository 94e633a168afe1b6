// The point-to-point primitive: global convergence, monotone error, speed caps, fitting.
#include <gtest/gtest.h>

#include <random>

#include "core/motion/lds.hpp"
#include "learning_fixtures.hpp"

namespace octamp::motion {
namespace {

TEST(Lds, ConvergesFromOneHundredRandomStarts) {
  LdsParameters p;
  p.goal = Pose::from({0.1, -0.2, 0.3}, Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 1, 0).normalized())));
  p.gain = 3.0;
  p.angular_gain = 3.0;
  p.max_speed = 0.5;
  p.max_angular_speed = 2.0;
  const Lds lds(p);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    const Pose start = Pose::from({u(rng), u(rng), u(rng)}, Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)));
    const Trajectory traj = lds.rollout(start, /*dt=*/0.002, /*duration=*/10.0);
    double previous_error = distance(start, p.goal) + 1e-12;
    double previous_angle = geometry::angle_between(start.orientation, p.goal.orientation) + 1e-12;
    for (const auto& point : traj) {
      // a Lyapunov function: the error never grows
      const double e = distance(point.pose, p.goal);
      const double a = geometry::angle_between(point.pose.orientation, p.goal.orientation);
      ASSERT_LE(e, previous_error + 1e-12) << "trial " << trial << " t=" << point.time;
      ASSERT_LE(a, previous_angle + 1e-9) << "trial " << trial << " t=" << point.time;
      previous_error = e;
      previous_angle = a;
    }
    EXPECT_LT(distance(traj.back().pose, p.goal), 1e-3) << "trial " << trial;
    EXPECT_LT(geometry::angle_between(traj.back().pose.orientation, p.goal.orientation), 1e-3) << "trial " << trial;
    EXPECT_NEAR(traj.back().pose.orientation.norm(), 1.0, 1e-12);
  }
}

TEST(Lds, RespectsSpeedCaps) {
  LdsParameters p;
  p.gain = 50.0;
  p.max_speed = 0.2;
  p.max_angular_speed = 0.5;
  const Lds lds(p);
  const Pose start = Pose::from({1.0, 0.0, 0.0}, Eigen::Quaterniond(Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitZ())));
  const double dt = 0.002;
  const Trajectory traj = lds.rollout(start, dt, 3.0);
  for (std::size_t i = 1; i < traj.size(); ++i) {
    const double h = traj[i].time - traj[i - 1].time;
    EXPECT_LE((traj[i].pose.position - traj[i - 1].pose.position).norm(), p.max_speed * h + 1e-12);
    EXPECT_LE(geometry::angle_between(traj[i].pose.orientation, traj[i - 1].pose.orientation),
              p.max_angular_speed * h + 1e-9);
  }
}

TEST(Lds, RolloutHasExactSampleCountAndEndTime) {
  const Lds lds(LdsParameters{});
  const Trajectory traj = lds.rollout(Pose::identity(), 0.002, 3.0);
  ASSERT_EQ(traj.size(), 1501u);
  EXPECT_DOUBLE_EQ(traj.back().time, 3.0);
}

TEST(Lds, FitTakesGoalAndTimingFromDemonstration) {
  const Pose start = Pose::from({0.0, 0.0, 0.3}, Eigen::Quaterniond::Identity());
  const Pose goal = Pose::from({0.2, 0.1, 0.05}, Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ())));
  const auto demo = testing::make_straight_demo(start, goal, 2.0, 500.0);
  const Lds lds = Lds::fit(demo.times, demo.poses);
  EXPECT_LT(distance(lds.parameters().goal, goal), 1e-12);
  EXPECT_DOUBLE_EQ(lds.parameters().duration, 2.0);
  // after the demonstrated duration about 1 % of the start error remains (a little more, since
  // the speed cap slows the first part of the exponential)
  const Trajectory traj = lds.rollout(start, 0.002);
  const double remaining = distance(traj.back().pose, goal) / distance(start, goal);
  EXPECT_LT(remaining, 0.02);
  EXPECT_GT(remaining, 0.001);
}

TEST(Lds, RejectsNonPositiveGain) {
  LdsParameters p;
  p.gain = 0.0;
  EXPECT_THROW((void)Lds(p), std::invalid_argument);
}

}  // namespace
}  // namespace octamp::motion
