#pragma once
// Where the KUKA LWR IV and its gripper live inside a compiled scene.

#include <array>

#include "sim/world/model.hpp"

namespace octamp::sim {

inline constexpr int kArmJoints = 7;
using JointVector = std::array<double, kArmJoints>;

/// Indices of the arm's joints, degrees of freedom, actuators and sites in a model, found by the
/// names of models/robot/lwr4_arm.xml (lwr_a1..lwr_a7, tcp, finger_l, finger_r).
struct ArmLayout {
  std::array<int, kArmJoints> joint{};
  std::array<int, kArmJoints> qpos{};
  std::array<int, kArmJoints> dof{};
  std::array<int, kArmJoints> actuator{};
  JointVector lower{};
  JointVector upper{};
  int tcp_site = -1;
  int flange_site = -1;
  int base_body = -1;
  int gripper_body = -1;
  std::array<int, 2> finger_body{-1, -1};
  std::array<int, 2> finger_qpos{-1, -1};
  std::array<int, 2> finger_dof{-1, -1};
  std::array<int, 2> finger_actuator{-1, -1};
  std::array<double, 2> finger_upper{};

  /// @throws NameError when the model lacks part of the robot.
  [[nodiscard]] static ArmLayout find(const Model& model);
};

}  // namespace octamp::sim
