#pragma once
// Rigid poses (position + unit quaternion) and the frame changes between them. Shared by core
// (motion primitives in object frames) and sim (poses read from the physics engine).

#include <Eigen/Geometry>

namespace octamp::geometry {

/// A rigid transform: `position` in metres and a unit `orientation`. Read `a_T_b` as the pose
/// of frame b expressed in frame a; `a_T_b * b_T_c` is then `a_T_c`. Copyable value type.
struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();

  [[nodiscard]] static Pose identity() { return {}; }
  /// @pre `q` is non-zero; it is normalised here so callers may pass slightly drifted values.
  [[nodiscard]] static Pose from(const Eigen::Vector3d& p, const Eigen::Quaterniond& q);

  [[nodiscard]] Pose inverse() const;
  [[nodiscard]] Pose operator*(const Pose& other) const;
  /// Maps a point given in this pose's frame into the parent frame.
  [[nodiscard]] Eigen::Vector3d transform(const Eigen::Vector3d& point) const;
};

/// `world_T_pose` re-expressed in the frame `world_T_frame`: frame⁻¹ · pose.
[[nodiscard]] Pose express_in(const Pose& world_T_frame, const Pose& world_T_pose);
/// Inverse of express_in: a pose given in `world_T_frame` mapped back into the world.
[[nodiscard]] Pose express_in_world(const Pose& world_T_frame, const Pose& frame_T_pose);

/// Rotation vector (axis · angle, angle in [0, π]) of a unit quaternion, taking the short way
/// around so that q and −q give the same answer.
[[nodiscard]] Eigen::Vector3d rotation_vector(const Eigen::Quaterniond& q);
/// Unit quaternion of a rotation vector; exact inverse of rotation_vector for angles below π.
[[nodiscard]] Eigen::Quaterniond quaternion_from_rotation_vector(const Eigen::Vector3d& r);
/// Geodesic angle between two orientations in [0, π].
[[nodiscard]] double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

/// Position distance in metres.
[[nodiscard]] inline double distance(const Pose& a, const Pose& b) { return (a.position - b.position).norm(); }

}  // namespace octamp::geometry

namespace octamp {
using geometry::Pose;
}
