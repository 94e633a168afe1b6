#pragma once
// Synthetic demonstrations shared by the learning tests: smooth, known motions so that the
// tests can compare fitted primitives against ground truth.

#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Geometry>

#include "core/geometry/pose.hpp"

namespace octamp::testing {

/// Minimum-jerk progress 0→1 over u ∈ [0, 1], zero velocity and acceleration at both ends.
inline double min_jerk(double u) { return u * u * u * (10.0 - 15.0 * u + 6.0 * u * u); }

/// A shaped motion: start → goal along min-jerk progress plus a sideways arc of height `bump`,
/// with a tilt about x that goes out to `tilt` rad and back (a pour-like rotation).
struct ShapedDemo {
  std::vector<double> times;
  std::vector<Pose> poses;
};

inline ShapedDemo make_shaped_demo(const Eigen::Vector3d& start, const Eigen::Vector3d& goal, double duration,
                                   double rate_hz, double bump = 0.05, double tilt = 0.8) {
  ShapedDemo d;
  const int n = static_cast<int>(std::lround(duration * rate_hz)) + 1;
  const Eigen::Vector3d side = Eigen::Vector3d::UnitZ();
  const Eigen::Quaterniond base(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  for (int i = 0; i < n; ++i) {
    const double t = duration * i / (n - 1);
    const double s = min_jerk(t / duration);
    const Eigen::Vector3d p = start + (goal - start) * s + side * (bump * std::sin(std::numbers::pi * s));
    const Eigen::Quaterniond q =
        base * Eigen::Quaterniond(Eigen::AngleAxisd(tilt * std::sin(std::numbers::pi * s), Eigen::Vector3d::UnitX()));
    d.times.push_back(t);
    d.poses.push_back(Pose::from(p, q));
  }
  return d;
}

/// A straight point-to-point motion with a steady rotation, min-jerk timed.
inline ShapedDemo make_straight_demo(const Pose& start, const Pose& goal, double duration, double rate_hz) {
  ShapedDemo d;
  const int n = static_cast<int>(std::lround(duration * rate_hz)) + 1;
  for (int i = 0; i < n; ++i) {
    const double t = duration * i / (n - 1);
    const double s = min_jerk(t / duration);
    d.times.push_back(t);
    d.poses.push_back(Pose::from(start.position + (goal.position - start.position) * s,
                                 start.orientation.slerp(s, goal.orientation)));
  }
  return d;
}

inline std::vector<Eigen::Vector3d> positions_of(const std::vector<Pose>& poses) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : poses) out.push_back(p.position);
  return out;
}

inline std::vector<Eigen::Quaterniond> orientations_of(const std::vector<Pose>& poses) {
  std::vector<Eigen::Quaterniond> out;
  for (const auto& p : poses) out.push_back(p.orientation);
  return out;
}

}  // namespace octamp::testing
