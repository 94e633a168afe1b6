#include "sim/control/robot.hpp"

#include <algorithm>
#include <cmath>

namespace octamp::sim {

Robot::Robot(const Model& model, ControllerConfig arm, GripperConfig gripper)
    : arm_(model, arm), gripper_(model, gripper) {}

void Robot::step(World& world) {
  world.stepBegin();
  arm_.update(world);
  gripper_.update(world);
  world.stepEnd();
  if (observer_) {
    observer_(world);
  }
}

void Robot::wait(World& world, double seconds) {
  const int steps = static_cast<int>(std::lround(seconds / world.model().timestep()));
  for (int i = 0; i < steps; ++i) {
    step(world);
  }
}

MotionResult Robot::moveTo(World& world, const Pose& world_T_tcp, double timeout) {
  arm_.setTarget(world_T_tcp);
  const double start = world.time();
  while (world.time() - start < timeout) {
    step(world);
    const MotionStatus s = arm_.status();
    if (s != MotionStatus::Moving) {
      return {s, world.time() - start};
    }
  }
  return {MotionStatus::Moving, world.time() - start};
}

bool Robot::shoulderBentBack(const World& world) const {
  const double a2 = world.raw()->qpos[arm_.layout().qpos[1]];
  return (a2 < 0.0) != (arm_.config().posture[1] < 0.0);
}

bool Robot::wristFlipped(const World& world) const {
  const double a6 = world.raw()->qpos[arm_.layout().qpos[5]];
  return (a6 < 0.0) != (arm_.config().posture[5] < 0.0);
}

bool Robot::returnToRestPosture(World& world, RestReturn when, double timeout) {
  if (when == RestReturn::Never || gripper_.graspedBody(world) >= 0) return false;
  const mjData* d = world.raw();
  double off_rest = 0.0;
  for (int i = 0; i < kArmJoints; ++i)
    off_rest = std::max(off_rest, std::abs(d->qpos[arm_.layout().qpos[i]] - arm_.config().posture[i]));
  const bool go = shoulderBentBack(world) || (when >= RestReturn::OffRestBranch && wristFlipped(world)) ||
                  (when == RestReturn::Always && off_rest > 0.05);
  if (!go) return false;
  if (!arm_.moveJointsTo(world, arm_.config().posture)) return false;
  const double start = world.time();
  while (world.time() - start < timeout && arm_.status() == MotionStatus::Moving) step(world);
  return arm_.status() == MotionStatus::Reached;
}

int Robot::grasp(World& world, double timeout) {
  gripper_.close();
  const double start = world.time();
  while (world.time() - start < timeout && !gripper_.settled(world)) {
    step(world);
  }
  // the fingers stop on the object before the set point runs out; let the force build up
  wait(world, 0.1);
  const int held = gripper_.graspedBody(world);
  arm_.setDetoursAllowed(held < 0);
  return held;
}

void Robot::release(World& world, double width, double timeout) {
  if (width < 0.0) {
    gripper_.open();
  } else {
    gripper_.openTo(width);
  }
  const double start = world.time();
  while (world.time() - start < timeout && !gripper_.settled(world)) {
    step(world);
  }
  arm_.setDetoursAllowed(true);
}

void setArmConfiguration(World& world, const ArmLayout& layout, const JointVector& q,
                         double finger_opening) {
  mjData* d = world.rawMutable();
  for (int i = 0; i < kArmJoints; ++i) {
    d->qpos[layout.qpos[i]] = q[i];
    d->qvel[layout.dof[i]] = 0.0;
  }
  for (int f = 0; f < 2; ++f) {
    d->qpos[layout.finger_qpos[f]] = finger_opening;
    d->qvel[layout.finger_dof[f]] = 0.0;
    d->ctrl[layout.finger_actuator[f]] = finger_opening;
  }
  world.forward();
}

}  // namespace octamp::sim
