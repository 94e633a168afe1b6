#pragma once
// Forward kinematics and Jacobians of the arm on a model of the robot alone.
//
// The controller's IK evaluates the TCP pose and its Jacobian several times per control step
// and thousands of times per rehearsal. On the scene's model, mj_kinematics and mj_comPos
// recompute every body, geom and site of the scene (the pouring scene: 30 water beads and the
// vessels' walls) and mj_jacSite clears 6 x nv numbers, for a result that depends on the
// robot's bodies only. The robot-only model (models/robot/lwr4_kinematics.xml) gives the same
// numbers bit for bit — the same bodies, joints, inertias and site in the same order, and the
// same finger positions, which enter the robot's subtree centre of mass and with it the
// rounding of the Jacobian — so a run is unchanged by where its kinematics were computed.

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/pose.hpp"
#include "sim/control/arm_layout.hpp"
#include "sim/control/scratch_data.hpp"

namespace octamp::sim {

/// MuJoCo writes Jacobians row-major, 3 x nv.
using JacobianRows = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>;

/// The robot-only model with its own scratch data, for one controller. Copyable (the scratch
/// is copied); the model is shared.
class ArmKinematics {
 public:
  /// The robot-only model for `scene`, or nullopt when the scene's robot is not that model's
  /// robot to the bit (another robot, another base pose, changed inertias: the controller then
  /// computes on the scene). @throws ModelLoadError when the robot-only model file is missing
  /// or does not compile (an installation fault, not a property of the scene).
  [[nodiscard]] static std::optional<ArmKinematics> matching(const Model& scene, const ArmLayout& scene_layout);

  /// Takes the robot's joints other than the arm's (the fingers) from scene data `d`: they
  /// move the subtree centre of mass the Jacobian is computed about.
  void takeOtherJoints(const mjData* d);

  /// TCP pose at arm joints `q`, and the 6 x 7 Jacobian (linear rows first) when asked.
  Pose tcp(const JointVector& q, Eigen::Matrix<double, 6, kArmJoints>* jacobian);

 private:
  ArmKinematics(std::shared_ptr<const Model> model, std::vector<std::pair<int, int>> other_qpos);

  std::shared_ptr<const Model> model_;
  ArmLayout layout_;
  ScratchData scratch_;
  std::vector<std::pair<int, int>> other_qpos_;  // (scene qpos address, robot-only qpos address)
  JacobianRows jacp_;
  JacobianRows jacr_;
};

/// TCP pose of the arm in data `d` after forward kinematics: read from the TCP site.
[[nodiscard]] Pose tcpFromSite(const mjData* d, int tcp_site);

/// Forward kinematics of model `m` in data `d` at arm joints `q` (the other joints as `d` has
/// them): the TCP pose, and the 6 x 7 Jacobian (linear rows first) when asked, through the 3 x nv
/// buffers `jacp`, `jacr`. One computation for the robot-only model and the scene, so both
/// round alike.
Pose armForwardKinematics(const mjModel* m, mjData* d, const ArmLayout& layout, const JointVector& q,
                          Eigen::Matrix<double, 6, kArmJoints>* jacobian, JacobianRows& jacp, JacobianRows& jacr);

}  // namespace octamp::sim
