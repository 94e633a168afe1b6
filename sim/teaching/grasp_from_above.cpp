#include "sim/teaching/grasp_from_above.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/control/scripted.hpp"

namespace octamp::sim {

namespace {

// half the height of a finger pad: a top grasp reaches this far below the tool centre point
constexpr double kPadHalfHeight = 0.0225;
// a covering cup's floor plate rests on the bottle's mouth and its wall reaches down over the
// neck, which widens from 0.025 m at the mouth to the bottle's 0.040 m 5 cm lower: the cup's
// wall (0.037 m) is the outermost thing for the top 3.5 cm of the neck. Fingers closing on the
// cup lower down would stop on the bottle, so a covering cup is held with the pads' lower edges
// at most its floor plus this far below its top. Not the whole 3.5 cm: the neck's twelve plates
// reach 0.0252 + 0.3 d m out at d below the mouth, 3.5 % more at their corners, and a cup lands
// up to 3 mm off the bottle's axis. 1.9 cm below the mouth leaves the pads 5 mm outside the
// neck's corners there and 2.2 cm of wall between them; lower, the neck presses a pad through
// the cup's wall as the cup lands, and opening the hand drags the cup off the mouth
constexpr double kBelowTheMouth = 0.019;
// m a cup lifted off the bottle or another cup is carried with its rim above what it was over:
// a clear centimetre, as a person lifts it. Replays of lifts taught 2 mm clear ended 4 mm or
// more lower, the neck still in the cup (with the deeper cups, where no carry height hides it).
constexpr double kClearOfWhatItWasOver = 0.01;

}  // namespace

/// Top pick: over the object, straight down, close, lift to carry height. A vessel is taken
/// `grasp_below_top` under its top; `lift_speed` > 0 lifts it clear of its support slowly first.
std::optional<std::string> pickFromAbove(Lesson& h, const std::string& object, double grasp_below_top, double lift_speed) {
  const int b = h.body(object);
  const Pose pose = h.world().bodyPose(b);
  const std::string& type = h.scene().spec().object(object).type;
  // a box or a 12-sided vessel looks the same every symmetric turn: take the pair of faces
  // nearest the yaw the wrist has with A7 centred. Nearest the present tool yaw would let the
  // wrist wind up over a plan, a quarter turn at a time, into its joint limit
  const double yaw = nearestSymmetricYaw(pose, h.centredWristYaw(), type == "box" ? kPi / 2.0 : kPi / 6.0);
  const Eigen::Quaterniond down = topDownOrientation(yaw);
  h.robot().release(h.world());
  if (auto e = h.rise(h.config().free_height + h.jitter(h.config().height_noise), "rise")) return e;
  const AlignedBox box = h.world().worldBoundingBox(b);
  // boxes are pinched at their centre; vessels a little under their top, where the walls are
  const double z = type == "box" ? pose.position.z() : box.max().z() - grasp_below_top;
  const Eigen::Vector3d grasp = Eigen::Vector3d(pose.position.x(), pose.position.y(), z) + h.jitterXY(0.002);
  // straight over to a point just inside the 0.2 m surveillance sphere above the object, then
  // straight down: the fingers come from above, where neighbouring stacks cannot be
  const Eigen::Vector3d above = grasp + Eigen::Vector3d(0, 0, h.approachAbove()) + h.jitterXY(h.config().position_noise);
  // A hand left facing sideways by a side placement is first turned to face down where it
  // is, up in the free space, and given the time that takes: from such a posture (A2 at its
  // limit, the wrist straight, as place-side-inverted leaves it) the turn stalls and the
  // controller's joint-space detour swings the base joint half a turn at half speed, about
  // 6 s before the hand can turn, more than the usual 8 s for the whole approach leaves.
  if (const Pose hand = h.tcp(); hand.orientation.angularDistance(down) > kPi / 4.0)
    if (auto e = h.go({hand.position, down}, "turn down", 2.5)) return e;
  if (auto e = h.go({above, down}, "approach")) return e;
  if (auto e = h.go({grasp, down}, "descend")) return e;
  if (auto e = h.closeOn(object)) return e;
  // lifting a cup off what it sits on: straight up, slowly, until its rim is clear, so friction
  // at the rim does not drag or tip what is underneath
  double rim_clear = 0.0;  // hand height at which the lifted object's lowest point clears what it was over
  if (lift_speed > 0.0) {
    rim_clear = grasp.z() + kClearOfWhatItWasOver + h.topBeneath(b) - h.world().worldBoundingBox(b).min().z();
    const ScopedSpeedLimits slow(h.robot().arm(), lift_speed, h.robot().arm().config().max_angular_speed);
    if (auto e = h.go({grasp + Eigen::Vector3d(0, 0, 0.06), down}, "lift clear")) return e;
  }
  // up to carry height, and never back down over what it came off: a taller bottle or a deeper
  // cup puts the rim of a cup lifted off the bottle still round the neck at the usual height
  const double carry = h.config().carry_height + h.jitter(h.config().height_noise);
  const Eigen::Vector3d lifted(grasp.x(), grasp.y(), std::max(carry, rim_clear));
  if (auto e = h.go({lifted, down}, "lift")) return e;
  return h.checkHeld(object, "lift");
}

std::optional<std::string> performGraspFromAbove(Lesson& h, const SkillStep& step) {
  // a cup over the bottle shows only its floor above the bottle's mouth (the bottle's neck
  // fills the rest of it), and a cup that is to cover the bottle next must go down over the
  // neck: both are held by that top band alone, the pads' lower edges clear of the mouth
  double below_top = step.use.grip == "bottom" ? 0.025 : 0.02;
  const bool covers_next = step.nextIs("set-down-from-above") && step.next_use->rest == "over-neck";
  if (step.use.grip == "over-neck" || (step.use.grip == "bottom" && covers_next)) {
    const double cover_band = h.scene().geometry(step.object()).floor + kBelowTheMouth;
    below_top = -(kPadHalfHeight - cover_band);
  }
  // off another cup or the bottle an upside-down cup is first lifted straight up and slowly:
  // its rim rests on what is below
  return pickFromAbove(h, step.object(), below_top, step.use.lift_clear ? 0.05 : 0.0);
}

std::string checkGraspFromAbove(const scenario::SkillUse& use) {
  if (!use.grip.empty() && use.grip != "rim" && use.grip != "bottom" && use.grip != "over-neck")
    return "grip '" + use.grip + "' is none of rim, bottom, over-neck";
  return "";
}

}  // namespace octamp::sim
