#include "sim/execution/physical_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace octamp::sim {

namespace {

double tiltOf(const Pose& p) {
  const double c = std::abs((p.orientation * Eigen::Vector3d::UnitZ()).z());  // upside down is not tilted
  return std::acos(std::clamp(c, -1.0, 1.0));
}

std::string newtons(double f) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f N", f);
  return b;
}

// beads on the floor or lying on the table outside every container
int spilled(const TaskScene& scene, const World& world) {
  const Water& w = scene.water();
  if (w.count() == 0) return 0;
  int inside = 0;
  for (const auto& o : scene.spec().objects)
    if (scene.model().findId(mjOBJ_GEOM, o.body + "_wall0") >= 0) inside += w.countInside(world, o.body);
  return w.count() - inside;
}

std::string bodyName(const mjModel* m, int body) {
  const char* n = body >= 0 ? mj_id2name(m, mjOBJ_BODY, body) : nullptr;
  return n ? n : "body " + std::to_string(body);
}

}  // namespace

PhysicalMonitor::PhysicalMonitor(const TaskScene& scene, const Robot& robot) : scene_(&scene), robot_(&robot) {
  for (const auto& o : scene.spec().objects) object_body_.push_back(scene.objectBody(o.name));
}

void PhysicalMonitor::begin(const World& world, const std::string& target, const std::vector<std::string>& participants) {
  target_ = target;
  const auto& objects = scene_->spec().objects;
  peak_force_.assign(objects.size(), 0.0);
  peak_link_.assign(objects.size(), -1);
  held_force_.assign(objects.size(), 0.0);
  held_by_.assign(objects.size(), -1);
  participant_.assign(objects.size(), false);
  for (std::size_t k = 0; k < objects.size(); ++k)
    participant_[k] = objects[k].name == target ||
                      std::find(participants.begin(), participants.end(), objects[k].name) != participants.end();
  start_tilt_.clear();
  for (const auto& o : scene_->spec().objects) start_tilt_.push_back(tiltOf(world.bodyPose(scene_->objectBody(o.name))));
  spilled_at_start_ = spilled(*scene_, world);
}

void PhysicalMonitor::sample(const World& world) {
  if (peak_force_.empty()) return;
  const int held = robot_->gripper().graspedBody(world);
  const auto& objects = scene_->spec().objects;
  const mjModel* m = world.rawModel();
  const mjData* d = world.raw();
  // straight off mjData: only contacts of the robot or the held object with a scene object
  // need their force, and this runs every step
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.exclude != 0) continue;
    const int b1 = m->geom_bodyid[c.geom1];
    const int b2 = m->geom_bodyid[c.geom2];
    const bool r1 = robot_->arm().isRobotBody(b1);
    const bool r2 = robot_->arm().isRobotBody(b2);
    if (r1 && r2) continue;
    // robot against object, or held object against another object
    int by = -1, other = -1;
    bool by_robot = false;
    if (r1 != r2) {
      by = r1 ? b1 : b2;
      other = r1 ? b2 : b1;
      by_robot = true;
      if (other == held) continue;
    } else if (held >= 0 && (b1 == held) != (b2 == held)) {
      by = held;
      other = b1 == held ? b2 : b1;
    } else {
      continue;
    }
    for (std::size_t k = 0; k < objects.size(); ++k) {
      if (object_body_[k] != other) continue;
      if (!by_robot && participant_[k]) break;
      mjtNum force[6];
      mj_contactForce(m, d, i, force);
      const double f = force[0];
      if (by_robot) {
        // the fingers closing on the target are the grasp itself
        if (objects[k].name == target_ && f < 30.0) break;
        if (f > peak_force_[k]) {
          peak_force_[k] = f;
          peak_link_[k] = by;
        }
      } else if (f > held_force_[k]) {
        held_force_[k] = f;
        held_by_[k] = by;
      }
      break;
    }
  }
}

std::string PhysicalMonitor::nameOf(int body) const {
  for (std::size_t k = 0; k < object_body_.size(); ++k)
    if (object_body_[k] == body) return scene_->spec().objects[k].name;
  return bodyName(scene_->model().raw(), body);
}

std::string PhysicalMonitor::explain(const World& world) const {
  std::string out;
  auto add = [&](const std::string& s) { out += (out.empty() ? "" : "; ") + s; };
  const auto& objects = scene_->spec().objects;
  const double table_top = scene_->partTop(scene_->spec().table_parts.front());
  for (std::size_t i = 0; i < objects.size() && i < peak_force_.size(); ++i) {
    const Pose p = world.bodyPose(scene_->objectBody(objects[i].name));
    const mjModel* m = world.rawModel();
    // the link is named in the parentheses, so the comparison's categories (which drop them)
    // still count the kind of failure, not the link
    if (peak_force_[i] > 2.0)
      add("the robot struck " + objects[i].name + " (peak " + newtons(peak_force_[i]) + ", its " +
          bodyName(m, peak_link_[i]) + ")");
    if (held_force_[i] > 2.0)
      add("the held " + nameOf(held_by_[i]) + " struck " + objects[i].name + " (peak " + newtons(held_force_[i]) + ")");
    if (p.position.z() < table_top - 0.05) add(objects[i].name + " fell off the table");
    else if (tiltOf(p) > start_tilt_[i] + 0.5 && robot_->gripper().graspedBody(world) != scene_->objectBody(objects[i].name))
      add(objects[i].name + " was knocked over (tilted " + std::to_string(static_cast<int>(tiltOf(p) * 180.0 / std::numbers::pi)) + " deg)");
  }
  const int now = spilled(*scene_, world);
  if (now > spilled_at_start_) add(std::to_string(now - spilled_at_start_) + " water beads spilled outside the containers");
  return out;
}

}  // namespace octamp::sim
