#include "sim/teaching/set_down_from_above.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace octamp::sim {

/// Sets the held object's lowest point down on `support`'s top, centred on it, from above.
/// `origin_above_top`, when given, is where the held object's origin comes to rest above the
/// support's top instead of its lowest point touching it (a cup covering the bottle).
std::optional<std::string> placeOnto(Lesson& h, const std::string& object, const std::string& support,
                                     std::optional<double> origin_above_top) {
  if (auto e = h.checkHeld(object, "carry")) return e;
  const int b = h.body(object);
  const Pose hand = h.tcp();
  const AlignedBox box = h.world().worldBoundingBox(b);
  const Eigen::Vector3d origin = h.world().bodyPose(b).position;
  const double rest = origin_above_top ? origin.z() - *origin_above_top : box.min().z();
  const Eigen::Vector3d hand_from_bottom = hand.position - Eigen::Vector3d(origin.x(), origin.y(), rest);
  // the object lands where the support's top is; a hair above it so the hand never presses
  // the object into the support
  const Eigen::Vector3d bottom = h.supportTop(support) + h.jitterXY(0.002) + Eigen::Vector3d(0, 0, 0.002);
  const Eigen::Vector3d goal = bottom + hand_from_bottom;
  // the same straight-over-then-down as a pick, above the support's own origin (its centre, or
  // a part's top) so the descent starts inside the support's surveillance sphere; never less
  // than 8 cm above the place pose, so the held object comes down onto it, not sideways
  const double frame_z = h.isPart(support) ? h.supportTop(support).z() : h.world().bodyPose(h.body(support)).position.z();
  const Eigen::Vector3d above(goal.x(), goal.y(), std::max(frame_z + h.approachAbove(), goal.z() + 0.08));
  // a held box may be set down turned by any quarter turn (it looks the same), so the wrist
  // takes the quarter turn that brings A7 nearest its centre, never winding up towards a limit
  Eigen::Quaterniond orientation = hand.orientation;
  if (h.scene().spec().object(object).type == "box") {
    const double now_yaw = toolYaw(hand);
    const double want = h.centredWristYaw();
    const double turn = (kPi / 2.0) * std::round(std::remainder(want - now_yaw, 2.0 * kPi) / (kPi / 2.0));
    orientation = Eigen::Quaterniond(Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ())) * hand.orientation;
  }
  // the held object hangs below the hand: turning the hand about the vertical through the hand
  // keeps it over the same place
  if (auto e = h.carryTo(b, hand_from_bottom, {above + h.jitterXY(h.config().position_noise), orientation}, {goal, orientation}))
    return e;
  if (auto e = h.lower({goal, orientation})) return e;
  h.robot().release(h.world());
  const Pose now = h.tcp();
  return h.go({Eigen::Vector3d(now.position.x(), now.position.y(),
                             std::max(now.position.z() + 0.08, h.config().free_height + h.jitter(h.config().height_noise))),
             now.orientation},
            "retreat");
}

std::optional<std::string> performSetDownFromAbove(Lesson& h, const SkillStep& step) {
  // covering: the cup goes down over the neck until its floor rests on the mouth, so its
  // origin (the outside of its floor) ends its floor's thickness above the mouth
  const auto origin_above_top =
      step.use.rest == "over-neck" ? std::optional<double>(h.scene().geometry(step.object()).floor) : std::nullopt;
  return placeOnto(h, step.object(), step.target(), origin_above_top);
}

std::string checkSetDownFromAbove(const scenario::SkillUse& use) {
  if (use.target == 0) return "a set-down needs the 'target' argument it goes onto";
  if (!use.rest.empty() && use.rest != "on-rim" && use.rest != "over-neck") return "rest '" + use.rest + "' is neither on-rim nor over-neck";
  return "";
}

}  // namespace octamp::sim
