#include "sim/control/arm_layout.hpp"

#include <string>

namespace octamp::sim {

ArmLayout ArmLayout::find(const Model& model) {
  const mjModel* m = model.raw();
  ArmLayout a;
  for (int i = 0; i < kArmJoints; ++i) {
    const std::string name = "lwr_a" + std::to_string(i + 1);
    const int j = model.jointId(name);
    a.joint[i] = j;
    a.qpos[i] = m->jnt_qposadr[j];
    a.dof[i] = m->jnt_dofadr[j];
    a.actuator[i] = model.actuatorId(name);
    a.lower[i] = m->jnt_range[2 * j];
    a.upper[i] = m->jnt_range[2 * j + 1];
  }
  a.tcp_site = model.siteId("tcp");
  a.flange_site = model.siteId("lwr_flange");
  a.base_body = model.bodyId("lwr_base");
  a.gripper_body = model.bodyId("gripper");
  const std::array<const char*, 2> fingers{"finger_l", "finger_r"};
  for (int f = 0; f < 2; ++f) {
    const int j = model.jointId(fingers[f]);
    a.finger_body[f] = model.bodyId(fingers[f]);
    a.finger_qpos[f] = m->jnt_qposadr[j];
    a.finger_dof[f] = m->jnt_dofadr[j];
    a.finger_actuator[f] = model.actuatorId(fingers[f]);
    a.finger_upper[f] = m->jnt_range[2 * j + 1];
  }
  return a;
}

}  // namespace octamp::sim
