#include "sim/control/gripper.hpp"

#include <algorithm>
#include <cmath>

namespace octamp::sim {

Gripper::Gripper(const Model& model, GripperConfig config)
    : model_(&model), config_(config), layout_(ArmLayout::find(model)) {
  goal_ = layout_.finger_upper[0];
  setpoint_ = goal_;
}

void Gripper::open() { goal_ = layout_.finger_upper[0]; }

void Gripper::openTo(double width) { goal_ = std::clamp(width / 2.0, 0.0, layout_.finger_upper[0]); }

void Gripper::close() { goal_ = config_.close_target; }

void Gripper::update(World& world) {
  const mjData* state = world.raw();
  if (!initialised_) {
    // start from where the fingers are, so a loaded state does not snap open
    setpoint_ = 0.5 * (state->qpos[layout_.finger_qpos[0]] + state->qpos[layout_.finger_qpos[1]]);
    initialised_ = true;
  }
  const double step = config_.finger_speed * world.model().timestep();
  setpoint_ += std::clamp(goal_ - setpoint_, -step, step);
  mjData* d = world.rawMutable();
  d->ctrl[layout_.finger_actuator[0]] = setpoint_;
  d->ctrl[layout_.finger_actuator[1]] = setpoint_;
}

double Gripper::width(const World& world) const {
  const mjData* d = world.raw();
  return d->qpos[layout_.finger_qpos[0]] + d->qpos[layout_.finger_qpos[1]];
}

bool Gripper::settled(const World& world) const {
  const mjData* d = world.raw();
  const bool at_goal = std::abs(setpoint_ - goal_) < 1e-9;
  const double speed = std::max(std::abs(d->qvel[layout_.finger_dof[0]]),
                                std::abs(d->qvel[layout_.finger_dof[1]]));
  return at_goal && speed < 1e-3;
}

int Gripper::graspedBody(const World& world) const {
  const mjModel* m = world.rawModel();
  const mjData* d = world.raw();
  // the movable body a finger touches in contact i, or -1
  const auto touched = [&](int i, int finger) {
    const int b1 = m->geom_bodyid[d->contact[i].geom1];
    const int b2 = m->geom_bodyid[d->contact[i].geom2];
    const int other = b1 == finger ? b2 : (b2 == finger ? b1 : -1);
    // the table and other static bodies are never grasped
    return (other > 0 && m->body_weldid[other] != 0) ? other : -1;
  };
  for (int i = 0; i < d->ncon; ++i) {
    const int candidate = touched(i, layout_.finger_body[0]);
    if (candidate < 0) {
      continue;
    }
    for (int k = 0; k < d->ncon; ++k) {
      if (touched(k, layout_.finger_body[1]) == candidate) {
        return candidate;
      }
    }
  }
  return -1;
}

}  // namespace octamp::sim
