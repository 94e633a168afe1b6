#include "sim/teaching/grasp_by_side.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/control/scripted.hpp"

namespace octamp::sim {

namespace {

// m from a cup's rim down to the pads' centres in a side grasp high on its wall: half a pad
// (0.0225 m) less half a millimetre
constexpr double kPadsUnderTheRim = 0.022;

}  // namespace

/// Side pick: the first free corridor (in the order of `preferred`) and wrist roll (the
/// fingers either way up: the gripper is symmetric, but A7 is not, and a vessel that is to be
/// turned next needs half a turn of travel left) with which the pick — and what follows it,
/// when the teacher knows — goes through in rehearsal; the first free one otherwise.
std::optional<std::string> pickBySide(Lesson& h, const std::string& object, const std::vector<double>& preferred,
                                      double height_above_table, const FollowUp& then) {
  std::vector<std::pair<double, double>> ways;  // (corridor yaw, wrist roll)
  for (const double yaw : preferred)
    if (h.freeApproach(object, {yaw}))
      for (const double roll : {0.0, kPi}) ways.emplace_back(yaw, roll);
  if (ways.empty()) return "approach: every side corridor to " + object + " is blocked by a neighbour";
  std::optional<std::pair<double, double>> pick_alone;  // the first way whose pick goes through
  for (const auto& candidate : ways) {
    // named copies, not structured bindings: clang 14 (the sanitizer build) cannot capture those
    const double yaw = candidate.first, roll = candidate.second;
    bool picked = false;
    const bool through = h.rehearse([&](Lesson& l) {
      auto e = pickBySideWith(l, object, yaw, roll, height_above_table);
      picked = !e;
      if (!e && then) e = then(l);
      return e;
    });
    if (through) return pickBySideWith(h, object, yaw, roll, height_above_table);
    if (picked && !pick_alone) pick_alone = std::make_pair(yaw, roll);
  }
  const auto way = pick_alone.value_or(ways.front());
  return pickBySideWith(h, object, way.first, way.second, height_above_table);
}

/// Side pick along corridor `yaw` with wrist roll `roll`, the pads `height_above_table` over
/// the object's bottom: in level beside it, close, lift.
std::optional<std::string> pickBySideWith(Lesson& h, const std::string& object, double yaw, double roll, double height_above_table) {
  const int b = h.body(object);
  const Pose pose = h.world().bodyPose(b);
  const double face = nearestSymmetricYaw(pose, yaw, kPi / 6.0);
  const Eigen::Quaterniond side = sideOrientation(face) * Eigen::Quaterniond(Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d dir(std::cos(face), std::sin(face), 0.0);
  const AlignedBox box = h.world().worldBoundingBox(b);
  const Eigen::Vector3d grasp = Eigen::Vector3d(pose.position.x(), pose.position.y(), box.min().z() + height_above_table) +
                                Eigen::Vector3d(0, 0, h.jitter(0.002));
  h.robot().release(h.world());
  if (std::abs(std::remainder(face, 2.0 * kPi)) < kPi / 4.0) {
    // the corridor from the robot's own side (both neighbouring parts occupied): a level hand
    // there brings the wrist towards the shoulder, and 10 cm short of an object on the middle
    // part no height above the table leaves the elbow (A4, 2.06 rad) enough reach. So the hand
    // comes down over the object's own part, turning level on the way, to 6 cm short of it and
    // 2 cm above the grasp, and goes in from there
    // Over the object the hand first turns about the vertical to the one facing from which
    // turning level is a pitch about the horizontal axis across the approach: the wrist then
    // swings back along the corridor found free. Turned level by the shortest turn from the
    // facing it came with, the tool axis would sweep sideways on the way down and the wrist
    // (18 cm behind the pads) pass a few centimetres over the neighbour's top, where a replay
    // a little lower strikes it
    const Pose now = h.tcp();
    const Eigen::Vector3d over(pose.position.x(), pose.position.y(), std::max(now.position.z(), h.config().free_height));
    const Eigen::Vector3d across(dir.y(), -dir.x(), 0.0);
    const Eigen::Quaterniond facing = Eigen::Quaterniond(Eigen::AngleAxisd(-kPi / 2.0, across)) * side;
    if (auto e = h.go({over, facing}, "over")) return e;
    const Eigen::Vector3d near = grasp - (0.06 + h.jitter(0.003)) * dir + Eigen::Vector3d(0, 0, 0.02);
    if (auto e = h.go({near, side}, "approach")) return e;
  } else {
    // in beside the object, fingers level and 8 cm short of it, a little above its top (inside
    // its surveillance sphere, so the transit there is one straight segment); then down beside
    // it and straight in, so the open fingers never sweep across its top
    const Eigen::Vector3d pre = grasp - (0.08 + h.jitter(0.003)) * dir;
    const Eigen::Vector3d pre_high(pre.x(), pre.y(), std::max(box.max().z() + 0.06, grasp.z() + 0.03));
    if (auto e = h.go({pre_high + h.jitterXY(h.config().position_noise), side}, "approach")) return e;
    if (auto e = h.go({pre, side}, "align")) return e;
  }
  if (auto e = h.go({grasp, side}, "enter")) return e;
  if (auto e = h.closeOn(object)) return e;
  // from the robot's side the lift also leans away from the robot, keeping the wrist off the
  // shoulder; 10 cm up is enough for a cup to be turned over in the hand without touching
  const bool robot_side = std::abs(std::remainder(face, 2.0 * kPi)) < kPi / 4.0;
  const Eigen::Vector3d lifted =
      robot_side ? Eigen::Vector3d(grasp + Eigen::Vector3d(0, 0, 0.10 + h.jitter(h.config().height_noise)) + 0.04 * dir)
                 : Eigen::Vector3d(grasp + Eigen::Vector3d(0, 0, 0.15 + h.jitter(h.config().height_noise)));
  if (auto e = h.go({lifted, side}, "lift")) return e;
  return h.checkHeld(object, "lift");
}

std::optional<std::string> performGraspBySide(Lesson& h, const SkillStep& step) {
  const std::string& object = step.object();
  const std::string& type = h.scene().spec().object(object).type;
  const int b = h.body(object);
  // the wrist (a 5.5 cm sphere 18 cm behind the pads) must clear the table, so a cup is
  // held high on its wall (the pads' upper edges half a millimetre under its rim), the bottle
  // at its middle (least torque, the water sloshes least)
  const ObjectGeometry& size = h.scene().geometry(object);
  double height = type == "cup" ? size.height - kPadsUnderTheRim : size.height / 2.0;
  // pick2turn: a cup about to be turned over is held as low as the wrist allows, so that
  // after the half turn the pads sit as high above its rim as possible and it drops the least
  // (held at h above its bottom it ends its height less h above what was its bottom)
  const bool upright_now = (h.world().bodyPose(b).orientation * Eigen::Vector3d::UnitZ()).z() > 0.0;
  const bool turn_next = step.nextIs("set-down-by-side") && step.next_use->upright != upright_now;
  if (type == "cup" && turn_next) height = kMinPadHeight;
  std::vector<double> preferred{kPi / 3.0, -kPi / 3.0, kPi / 6.0, -kPi / 6.0, 0.0};
  const Eigen::Vector3d at = h.world().bodyPose(b).position;
  if (step.nextIs("pour")) {
    // pick2pour: come in so the hand faces along the line to the cup; the tilt about the
    // pinch axis then swings the mouth towards the cup, not back over the bottle's own part
    const std::optional<SkillStep> pour = step.following();
    const Eigen::Vector3d c = h.world().bodyPose(h.body(pour->target())).position;
    if (c.y() > at.y()) std::swap(preferred[0], preferred[1]);
  } else if (step.nextIs("set-down-by-side") || step.nextIs("set-down-from-above")) {
    // pick2place: come in from the side away from the destination, so carrying it there is a
    // forward motion of the arm and the fingers never sweep over the destination part
    const std::string& to = step.following()->target();
    if (h.isPart(to) && h.supportTop(to).y() > at.y()) std::swap(preferred[0], preferred[1]);
  }
  // the pick is rehearsed with the next action's usual way (inside a rehearsal nothing is
  // rehearsed again, so a skill performed there goes its first way)
  FollowUp then;
  if (const std::optional<SkillStep> next = step.following()) {
    const Skill* skill = findSkill(next->use.skill);
    then = [skill, action = next->action, use = next->use](Lesson& l) { return skill->perform(l, SkillStep{action, use}); };
  }
  return pickBySide(h, object, preferred, height, then);
}

std::string checkGraspBySide(const scenario::SkillUse&) { return ""; }

}  // namespace octamp::sim
