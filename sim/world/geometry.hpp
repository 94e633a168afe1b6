#pragma once
// The geometry currency the sim layer hands out: core's Pose (position + unit quaternion) and
// Eigen types, so what the physics reports feeds core (predicates, motion primitives) unchanged.

#include <Eigen/Geometry>

#include "core/geometry/pose.hpp"

namespace octamp::sim {

/// Rigid pose, world_T_body unless said otherwise: the one pose type of octamp.
using Pose = geometry::Pose;

/// Spatial velocity of a body's frame origin, both parts in world coordinates.
struct Twist {
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();
};

/// Axis-aligned box, in the frame it is said to be in.
using AlignedBox = Eigen::AlignedBox3d;

/// The pose as an Eigen isometry, for chains of transforms and point mapping.
[[nodiscard]] inline Eigen::Isometry3d toIsometry(const Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = p.orientation.toRotationMatrix();
  t.translation() = p.position;
  return t;
}

/// The pose of an Eigen isometry (its rotation re-normalised as a quaternion).
[[nodiscard]] inline Pose fromIsometry(const Eigen::Isometry3d& t) {
  return Pose::from(t.translation(), Eigen::Quaterniond(t.rotation()));
}

}  // namespace octamp::sim
