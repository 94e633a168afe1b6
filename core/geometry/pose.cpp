#include "core/geometry/pose.hpp"

#include <cmath>

namespace octamp::geometry {

Pose Pose::from(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  return Pose{p, q.normalized()};
}

Pose Pose::inverse() const {
  const Eigen::Quaterniond qi = orientation.conjugate();
  return Pose{-(qi * position), qi};
}

Pose Pose::operator*(const Pose& other) const {
  // Renormalise so that long chains of compositions do not drift off the unit sphere.
  return Pose{position + orientation * other.position, (orientation * other.orientation).normalized()};
}

Eigen::Vector3d Pose::transform(const Eigen::Vector3d& point) const { return position + orientation * point; }

Pose express_in(const Pose& world_T_frame, const Pose& world_T_pose) { return world_T_frame.inverse() * world_T_pose; }

Pose express_in_world(const Pose& world_T_frame, const Pose& frame_T_pose) { return world_T_frame * frame_T_pose; }

Eigen::Vector3d rotation_vector(const Eigen::Quaterniond& q_in) {
  Eigen::Quaterniond q = q_in;
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d v = q.vec();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v;  // first-order term; exact enough where sin(θ/2) ≈ θ/2
  const double angle = 2.0 * std::atan2(s, q.w());
  return v * (angle / s);
}

Eigen::Quaterniond quaternion_from_rotation_vector(const Eigen::Vector3d& r) {
  const double angle = r.norm();
  if (angle < 1e-12) return Eigen::Quaterniond(1.0, 0.5 * r.x(), 0.5 * r.y(), 0.5 * r.z()).normalized();
  const double half = 0.5 * angle;
  const Eigen::Vector3d v = r * (std::sin(half) / angle);
  return Eigen::Quaterniond(std::cos(half), v.x(), v.y(), v.z());
}

double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  // atan2 through rotation_vector keeps precision for tiny angles, where acos(|a·b|) does not.
  return rotation_vector(a.conjugate() * b).norm();
}

}  // namespace octamp::geometry
