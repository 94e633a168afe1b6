#include "sim/teaching/lesson.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/profiling/time_ledger.hpp"
#include "sim/control/scripted.hpp"
#include "sim/grasp/held_object.hpp"

namespace octamp::sim {

namespace {

// how far (m) and how much (rad) an object the hand neither held nor took may have moved when a
// rehearsed way counts as having left it alone: a brush that shifts a cup a few millimetres
// leaves it standing, one that moves it a centimetre has pushed it
constexpr double kDisturbedDistance = 0.01;
constexpr double kDisturbedAngle = 0.2;
// m from its goal within which a lowering held back with the object resting on something has set
// it down (the stored replay's PlayerConfig::set_down_distance)
constexpr double kSetDownDistance = 0.02;

}  // namespace

double toolYaw(const Pose& tcp) {
  const Eigen::Vector3d y = tcp.orientation * Eigen::Vector3d::UnitY();
  // topDownOrientation(yaw) turns the tool's y axis to the angle yaw - pi/2
  return std::atan2(y.y(), y.x()) + std::numbers::pi / 2.0;
}

int Lesson::body(const std::string& name) const {
  for (const auto& p : scene_.spec().table_parts)
    if (p == name) return scene_.partBody(p);
  return scene_.objectBody(name);
}

bool Lesson::isPart(const std::string& name) const {
  const auto& parts = scene_.spec().table_parts;
  return std::find(parts.begin(), parts.end(), name) != parts.end();
}

double Lesson::centredWristYaw() {
  JointVector q = robot_.arm().referenceJoints();
  q[6] = 0.0;
  return toolYaw(robot_.arm().forwardKinematics(q));
}

double Lesson::safeHeight(int held, double hand_above_bottom, double clearance) const {
  double top = 0.0;
  for (const auto& o : scene_.spec().objects) {
    const int ob = scene_.objectBody(o.name);
    if (ob != held) top = std::max(top, world_.worldBoundingBox(ob).max().z());
  }
  for (const auto& p : scene_.spec().table_parts) top = std::max(top, scene_.partTop(p));
  return top + clearance + hand_above_bottom;
}

double Lesson::topBeneath(int held) const {
  const AlignedBox held_box = world_.worldBoundingBox(held);
  const double held_radius = 0.5 * std::max(held_box.sizes().x(), held_box.sizes().y());
  const Eigen::Vector2d axis = world_.bodyPose(held).position.head<2>();
  double top = 0.0;
  for (const auto& p : scene_.spec().table_parts) top = std::max(top, scene_.partTop(p));
  for (const auto& o : scene_.spec().objects) {
    const int ob = scene_.objectBody(o.name);
    if (ob == held) continue;
    const AlignedBox box = world_.worldBoundingBox(ob);
    const double radius = 0.5 * std::max(box.sizes().x(), box.sizes().y());
    if (box.max().z() < held_box.max().z() && (world_.bodyPose(ob).position.head<2>() - axis).norm() < held_radius + radius)
      top = std::max(top, box.max().z());
  }
  return top;
}

bool Lesson::standsInTheWay(int held, const Eigen::Vector3d& from, const Eigen::Vector3d& to, double bottom_z) const {
  const AlignedBox held_box = world_.localBoundingBox(held);
  const double held_radius = 0.5 * std::max(held_box.sizes().x(), held_box.sizes().y());
  const Eigen::Vector2d a = from.head<2>(), ab = to.head<2>() - a;
  for (const auto& o : scene_.spec().objects) {
    const int ob = scene_.objectBody(o.name);
    if (ob == held) continue;
    const AlignedBox box = world_.worldBoundingBox(ob);
    if (box.max().z() <= bottom_z) continue;
    const Eigen::Vector2d p = world_.bodyPose(ob).position.head<2>();
    const double t = ab.squaredNorm() > 1e-12 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    const AlignedBox local = world_.localBoundingBox(ob);
    const double radius = 0.5 * std::max(local.sizes().x(), local.sizes().y());
    if ((a + t * ab - p).norm() < radius + held_radius + 0.02) return true;
  }
  return false;
}

std::optional<std::string> Lesson::carryTo(int held, const Eigen::Vector3d& hand_from_bottom, const Pose& above,
                                     const Pose& lower) {
  if (tcp().position.z() < safeHeight(held, hand_from_bottom.z(), kCarryClearance) &&
      !rehearse([&](Lesson& l) -> std::optional<std::string> {
        if (auto e = l.carryWith(held, hand_from_bottom, above, kCarryClearance)) return e;
        return l.lower(lower);
      }))
    return carryWith(held, hand_from_bottom, above, kMinCarryClearance);
  return carryWith(held, hand_from_bottom, above, kCarryClearance);
}

std::optional<std::string> Lesson::carryWith(int held, const Eigen::Vector3d& hand_from_bottom, const Pose& above,
                                       double clearance) {
  const Pose now = tcp();
  const double safe = safeHeight(held, hand_from_bottom.z(), clearance);
  if (std::min(now.position.z(), above.position.z()) >= safe) return go(above, "transfer");
  const double z = std::max({safe, now.position.z(), above.position.z()});
  if (now.position.z() < z - 0.005)
    if (auto e = go({Eigen::Vector3d(now.position.x(), now.position.y(), z), now.orientation}, "lift over")) return e;
  if (auto e = go({Eigen::Vector3d(above.position.x(), above.position.y(), z), above.orientation}, "carry over")) return e;
  return go(above, "transfer");
}

std::optional<std::string> Lesson::lower(const Pose& goal) {
  auto e = go(goal, "lower");
  if (e && feltSetDown(robot_, world_, goal.position, kSetDownDistance))
    return std::nullopt;
  return e;
}

Eigen::Vector3d Lesson::supportTop(const std::string& name) const {
  if (isPart(name)) {
    const Eigen::Vector2d c = scene_.partRegion(name).region.center();
    return {c.x(), c.y(), scene_.partTop(name)};
  }
  const int b = body(name);
  const AlignedBox box = world_.worldBoundingBox(b);
  const Eigen::Vector3d p = world_.bodyPose(b).position;
  return {p.x(), p.y(), box.max().z()};
}

std::optional<std::string> Lesson::go(const Pose& target, const std::string& phase, double timeout_factor) {
  const MotionResult r = robot_.moveTo(world_, target, timeout_factor * config_.timeout);
  if (r.status == MotionStatus::Reached) return std::nullopt;
  return phase + ": " + (r.status == MotionStatus::Moving ? std::string("timed out") : explainStatus(robot_.arm(), r.status));
}

std::optional<std::string> Lesson::rise(double height, const std::string& phase) {
  const Pose now = tcp();
  if (now.position.z() >= height - 0.01) return std::nullopt;
  return go({Eigen::Vector3d(now.position.x(), now.position.y(), height), now.orientation}, phase);
}

std::optional<std::string> Lesson::closeOn(const std::string& object) {
  const int b = body(object);
  if (robot_.grasp(world_) != b) {
    char gap[32];
    std::snprintf(gap, sizeof gap, "%.1f mm", robot_.gripper().width(world_) * 1000.0);
    return "grasp: the fingers closed to " + std::string(gap) + " without holding " + object;
  }
  return std::nullopt;
}

std::optional<std::string> Lesson::checkHeld(const std::string& object, const std::string& phase) {
  if (robot_.gripper().graspedBody(world_) != body(object)) return phase + ": " + object + " slipped out of the grasp";
  return std::nullopt;
}

std::optional<double> Lesson::freeApproach(const std::string& object, const std::vector<double>& preferred) const {
  const int b = body(object);
  const Eigen::Vector3d p = world_.bodyPose(b).position;
  for (const double yaw : preferred)
    if (corridorFree(p, yaw, b)) return yaw;
  return std::nullopt;
}

bool Lesson::corridorFree(const Eigen::Vector3d& p, double yaw, int own) const {
  const Eigen::Vector2d dir(std::cos(yaw), std::sin(yaw));
  for (const auto& o : scene_.spec().objects) {
    const int ob = scene_.objectBody(o.name);
    if (ob == own || robot_.gripper().graspedBody(world_) == ob) continue;
    const Eigen::Vector2d q = world_.bodyPose(ob).position.head<2>() - p.head<2>();
    const double along = -q.dot(dir);             // how far back along the approach it stands
    const double across = std::abs(q.x() * dir.y() - q.y() * dir.x());
    const AlignedBox b = world_.localBoundingBox(ob);
    const double radius = 0.5 * std::max(b.sizes().x(), b.sizes().y());
    if (along > 0.0 && along < 0.30 && across < radius + 0.075) return false;
  }
  return true;
}

bool Lesson::rehearse(const FollowUp& act) {
  if (imagining_) return true;
  const profiling::Scope scope("rehearsal");
  World imagined = world_.clone();
  Robot hand = robot_;
  hand.setObserver({});
  std::mt19937_64 same_rng = rng_;
  Lesson rehearsal(scene_, imagined, hand, config_, same_rng);
  rehearsal.imagining_ = true;
  const int held_before = hand.gripper().graspedBody(imagined);
  std::vector<std::pair<int, Pose>> standing;
  for (const auto& o : scene_.spec().objects)
    if (const int b = scene_.objectBody(o.name); b != held_before) standing.emplace_back(b, imagined.bodyPose(b));
  if (act(rehearsal).has_value()) return false;
  const int held_after = hand.gripper().graspedBody(imagined);
  for (const auto& [b, was] : standing) {
    if (b == held_after) continue;
    const Pose now = imagined.bodyPose(b);
    if ((now.position - was.position).norm() > kDisturbedDistance ||
        now.orientation.angularDistance(was.orientation) > kDisturbedAngle)
      return false;
  }
  return true;
}

}  // namespace octamp::sim
