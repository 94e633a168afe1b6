#include "sim/execution/held_object.hpp"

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
                                         const std::string& target) {
  const auto* o = heldSpec(scene, robot, world, target);
  if (o == nullptr) return std::nullopt;
  const Pose object = world.bodyPose(scene.objectBody(o->name));
  return PresentGrasp{robot.arm().tcpPose(world).inverse() * object, targetFrame(scene, world, target).inverse() * object,
                      yawSymmetry(o->type)};
}

}  // namespace octamp::sim
