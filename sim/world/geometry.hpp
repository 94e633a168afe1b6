#pragma once
// The geometry currency the sim layer hands out: Eigen types, as core/geometry uses.

#include <Eigen/Geometry>

namespace octamp::sim {

/// Rigid pose: position and unit quaternion (world_T_body unless said otherwise).
struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();

  [[nodiscard]] Eigen::Isometry3d isometry() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = orientation.toRotationMatrix();
    t.translation() = position;
    return t;
  }
  [[nodiscard]] static Pose fromIsometry(const Eigen::Isometry3d& t) {
    return Pose{t.translation(), Eigen::Quaterniond(t.rotation()).normalized()};
  }
};

/// Spatial velocity of a body's frame origin, both parts in world coordinates.
struct Twist {
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();
};

/// Axis-aligned box, in the frame it is said to be in.
using AlignedBox = Eigen::AlignedBox3d;

/// Angle in radians between two orientations.
[[nodiscard]] inline double angleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b);
}

}  // namespace octamp::sim
