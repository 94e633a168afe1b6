#pragma once
// The arm's kinematics read from its URDF (urdfdom): the single source of truth the MJCF arm is
// checked against.

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "sim/world/error.hpp"

namespace octamp::sim {

/// The URDF could not be read or lacks the requested chain.
class UrdfError : public SimError {
 public:
  explicit UrdfError(const std::string& message) : SimError(message) {}
};

/// One joint of a serial chain: fixed transform from the parent link, then motion about `axis`.
struct UrdfJoint {
  std::string name;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  bool revolute = true;  // false: fixed
  double lower = 0.0;
  double upper = 0.0;
};

/// Serial chain from a root link to a tip link of a URDF, with forward kinematics.
class UrdfChain {
 public:
  /// Parses `path` and walks from `tip` up to `root`. @throws UrdfError.
  UrdfChain(const std::filesystem::path& path, const std::string& root, const std::string& tip);

  [[nodiscard]] const std::vector<UrdfJoint>& joints() const noexcept { return joints_; }
  /// Number of moving joints, in chain order.
  [[nodiscard]] int dof() const noexcept { return dof_; }
  /// root_T_tip for joint values q (moving joints in chain order).
  [[nodiscard]] Eigen::Isometry3d forward(const std::vector<double>& q) const;

 private:
  std::vector<UrdfJoint> joints_;
  int dof_ = 0;
};

}  // namespace octamp::sim
