#include "sim/grasp/held_object.hpp"

#include "sim/scenario/target_frame.hpp"

namespace octamp::sim {

namespace {

const scenario::ScenarioObject* heldSpec(const TaskScene& scene, const Robot& robot, const World& world,
                                         const std::string& target) {
  if (!robot.gripper().closing()) return nullptr;
  const int body = robot.gripper().graspedBody(world);
  if (body < 0) return nullptr;
  for (const auto& o : scene.spec().objects)
    if (o.name != target && scene.objectBody(o.name) == body) return &o;
  return nullptr;
}

}  // namespace

std::string heldObject(const TaskScene& scene, const Robot& robot, const World& world, const std::string& target) {
  const auto* o = heldSpec(scene, robot, world, target);
  return o ? o->name : std::string();
}

std::optional<PresentGrasp> presentGrasp(const TaskScene& scene, const Robot& robot, const World& world,
                                         const std::string& target, std::optional<double> near_yaw) {
  const auto* o = heldSpec(scene, robot, world, target);
  if (o == nullptr) return std::nullopt;
  const Pose object = world.bodyPose(scene.objectBody(o->name));
  return PresentGrasp{robot.arm().tcpPose(world).inverse() * object, targetFrame(scene, world, target, near_yaw).inverse() * object,
                      yawSymmetry(o->type)};
}

bool feltSetDown(const Robot& robot, const World& world, const Eigen::Vector3d& goal, double within) {
  return (robot.arm().tcpPose(world).position - goal).norm() < within && heldObjectIsSupported(robot, world);
}

bool heldObjectIsSupported(const Robot& robot, const World& world) {
  const int held = robot.gripper().graspedBody(world);
  if (held < 0) return false;
  for (const Contact& c : world.contacts()) {
    if (c.normal_force <= 0.0 || (c.body1 == held) == (c.body2 == held)) continue;
    const int other = c.body1 == held ? c.body2 : c.body1;
    if (robot.arm().isRobotBody(other)) continue;
    // the normal points from body1 to body2: the support pushes the held object upwards
    const Eigen::Vector3d up_on_held = c.body1 == held ? Eigen::Vector3d(-c.normal) : c.normal;
    if (up_on_held.z() > 0.5) return true;
  }
  return false;
}

}  // namespace octamp::sim
