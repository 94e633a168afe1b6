#include "sim/scenario/target_frame.hpp"

#include <cmath>
#include <numbers>

namespace octamp::sim {

double yawSymmetry(const std::string& type) { return type == "box" ? std::numbers::pi / 2.0 : std::numbers::pi / 6.0; }

Pose targetFrame(const TaskScene& scene, const World& world, const std::string& name, std::optional<double> near_yaw) {
  for (const auto& p : scene.spec().table_parts) {
    if (p != name) continue;
    const auto& region = scene.partRegion(p);
    const Eigen::Vector2d c = region.region.center();
    return {Eigen::Vector3d(c.x(), c.y(), scene.partTop(p)), Eigen::Quaterniond::Identity()};
  }
  const auto& object = scene.spec().object(name);  // throws naming the scenario file
  const Pose pose = world.bodyPose(scene.objectBody(name));
  const Eigen::Vector3d x = pose.orientation * Eigen::Vector3d::UnitX();
  Eigen::Vector3d axis = x;
  // an object lying with its x axis near the vertical has no usable yaw there; its y axis has
  if (std::hypot(x.x(), x.y()) < 0.3) axis = pose.orientation * Eigen::Vector3d::UnitY();
  const double yaw = std::atan2(axis.y(), axis.x());
  const double symmetry = yawSymmetry(object.type);
  const double reference = near_yaw.value_or(0.0);
  const double nearest = yaw - symmetry * std::round((yaw - reference) / symmetry);
  // the origin is the object's centre, not its body origin (a container's is the middle of its
  // bottom): the surveillance sphere then surrounds the whole object, so a hand coming in over a
  // 20 cm bottle's top enters the sphere before it turns down beside the bottle
  const Eigen::Vector3d centre = world.worldBoundingBox(scene.objectBody(name)).center();
  return {centre, Eigen::Quaterniond(Eigen::AngleAxisd(nearest, Eigen::Vector3d::UnitZ()))};
}

Pose robotBase(const World& world) { return world.bodyPose("lwr_base"); }

std::optional<double> worldYaw(const World& world, std::optional<double> base_yaw) {
  if (!base_yaw) return std::nullopt;
  const Eigen::Vector3d x = robotBase(world).orientation * Eigen::Vector3d(std::cos(*base_yaw), std::sin(*base_yaw), 0.0);
  return std::atan2(x.y(), x.x());
}

}  // namespace octamp::sim
