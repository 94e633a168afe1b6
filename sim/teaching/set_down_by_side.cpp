#include "sim/teaching/set_down_by_side.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/teaching/ways_off.hpp"

namespace octamp::sim {

/// Sets a side-held vessel down on the part, upright or upside down, then backs off along
/// the approach and rises. A vessel held the other way up (or left on its side) is first
/// turned about the (horizontal) approach. The hand goes no lower than kMinPadHeight above
/// the part: below it the wrist meets the table, so a vessel held higher on its wall than
/// that is let go just above the part and drops the rest of the way onto its rim or bottom.

std::optional<std::string> placeBySide(Lesson& h, const std::string& object, const std::string& part, bool want_upright) {
  if (auto e = h.checkHeld(object, "carry")) return e;
  // the roll about the approach axis (horizontal in a side grasp) that brings the vessel's
  // axis up (or down): a half turn when it is held the other way up, less when a motion that
  // went wrong left it on its side — a person finishes the turn before setting it down
  const Pose held_hand = h.tcp();
  const Eigen::Vector3d a = held_hand.orientation * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d v = h.world().bodyPose(h.body(object)).orientation * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d w(0.0, 0.0, want_upright ? 1.0 : -1.0);
  const Eigen::Vector3d vp = v - v.dot(a) * a, wp = w - w.dot(a) * a;
  const double roll = std::atan2(a.dot(vp.cross(wp)), vp.dot(wp));
  // the wrist sits 18 cm behind the pads along the approach, at the pads' height: set down
  // with the hand facing the part from a neighbour, it comes down onto what stands there.
  // So the hand turns about the vertical on the way, as little as frees the part behind the
  // wrist; it keeps its heading when that is free, or when no turn frees it. Kept, the
  // heading may not go at all: a bottle that poured across the middle part, the hand turned
  // 30 degrees towards the cup on the way (pour), brought back to the right part pointing
  // along the table runs A6 into its limit on the transfer; then the turns that keep the
  // part behind the wrist free are tried after it
  const Eigen::Vector3d dest = h.supportTop(part);
  const double heading = std::atan2(a.y(), a.x());
  std::vector<double> yaws;
  const bool kept_free = h.corridorFree(dest, heading, h.body(object));
  if (kept_free) yaws.push_back(0.0);
  for (const double t : {kPi / 6.0, -kPi / 6.0, kPi / 3.0, -kPi / 3.0})
    if (h.corridorFree(dest, heading + t, h.body(object))) yaws.push_back(t);
  if (!kept_free) yaws.push_back(0.0);
  std::vector<Turn> ways;
  if (std::abs(roll) <= 0.35) {
    ways.push_back(Turn{});
  } else if (std::abs(roll) > 2.6) {
    // a half turn has no shortest way round: first the way that brings A7 back towards its
    // centre (it has too little travel left for the other), then the other; the vessel turns
    // about the pads, its far end at most 6 cm from them, so 12 cm of pad height over the part
    // clears the table, more clears what stands on the neighbouring parts
    const double centring = h.robot().arm().referenceJoints()[6] > 0.0 ? -kPi : kPi;
    for (const double lift : {0.12, 0.20}) {
      ways.push_back({centring, lift});
      ways.push_back({-centring, lift});
    }
  } else {
    // the rest of a turn a stored motion began and left unfinished: the short way first,
    // then the long way round, back through where the vessel started: a wrist that stopped
    // the turn at A7's limit cannot go on the short way
    ways = {{roll, 0.12}, {roll, 0.20}, {roll - std::copysign(2.0 * kPi, roll), 0.12},
            {roll - std::copysign(2.0 * kPi, roll), 0.20}};
  }
  std::vector<Turn> tried;
  for (const double y : yaws)
    for (Turn way : ways) {
      way.yaw = y;
      tried.push_back(way);
    }
  if (tried.size() == 1) return placeBySideWith(h, object, part, tried.front());
  // a person feels whether the wrist will go round before going: each way is tried on a copy
  // of the scene (nothing recorded, the same hand-shake), the first that sets the vessel down
  // is performed; when none does, the first is, and fails where the physics says
  for (const Turn& way : tried)
    if (h.rehearse([&](Lesson& l) { return placeBySideWith(l, object, part, way); })) return placeBySideWith(h, object, part, way);
  return placeBySideWith(h, object, part, tried.front());
}

/// placeBySide in one way `turn`: turn the vessel in the hand, carry it over the part, lower
/// it, let go and leave it by the first way off that leaves the scene standing.
std::optional<std::string> placeBySideWith(Lesson& h, const std::string& object, const std::string& part, const Turn& turn) {
  if (auto e = turnInHand(h, object, part, turn)) return e;
  const int b = h.body(object);
  const Pose held = h.tcp();
  // the vessel turns with the hand about the pads
  const Eigen::Quaterniond heading(Eigen::AngleAxisd(turn.yaw, Eigen::Vector3d::UnitZ()));
  const Pose hand{held.position, heading * held.orientation};
  const AlignedBox box = h.world().worldBoundingBox(b);
  const Eigen::Vector3d origin = h.world().bodyPose(b).position;
  const Eigen::Vector3d hand_from_bottom = heading * (held.position - Eigen::Vector3d(origin.x(), origin.y(), box.min().z()));
  const Eigen::Vector3d top = h.supportTop(part) + h.jitterXY(0.002);
  Eigen::Vector3d goal = top + Eigen::Vector3d(0, 0, 0.002) + hand_from_bottom;
  goal.z() = std::max(goal.z(), top.z() + kMinPadHeight);
  const Eigen::Vector3d above = goal + Eigen::Vector3d(0, 0, 0.12 + h.jitter(h.config().height_noise));
  // over what stands in the way, as any carry: a bottle that has just poured stands beside
  // the cup it poured into, its bottom below the neighbouring cups' rims, and taken straight
  // back to its part it sweeps a cup off the middle part. Only then: lifting over everything
  // on the table whenever anything there is taller takes the hand half a metre up for a cup
  // set down where it was turned, and leaves the arm in a posture that blocks the next pour
  const Pose transfer{Eigen::Vector3d(above.x(), above.y(), std::max(above.z(), hand.position.z())), hand.orientation};
  if (h.standsInTheWay(b, origin, transfer.position - hand_from_bottom, box.min().z())) {
    if (auto e = h.carryTo(b, hand_from_bottom, transfer, {goal, hand.orientation})) return e;
  } else if (auto e = h.go(transfer, "transfer")) {
    return e;
  }
  if (auto e = h.go({above, hand.orientation}, "approach")) return e;
  if (auto e = h.lower({goal, hand.orientation})) return e;
  // imagined, a placing ends with the vessel set down in the hand: the ways being weighed
  // differ in the turn and the lowering, and letting go and backing off are what they are
  if (h.imagining()) return std::nullopt;
  h.robot().release(h.world());
  const Eigen::Vector3d dir = hand.orientation * Eigen::Vector3d::UnitZ();
  // placed from the robot's side: backing off towards the robot folds the elbow past its
  // limit, so the open fingers rise straight off the vessel first. From elsewhere the hand
  // backs off along its approach, unless the wrist cannot: a half turn can leave A7 so near
  // its limit that a few centimetres back run it in, and a person whose hand will not go
  // back that way lifts it off. And the other way round: a hand rising off a cup set down
  // beside the covered bottle that touches it backs off instead. Felt in rehearsal, as any
  // way a person is unsure of
  const bool robot_side = std::abs(std::atan2(dir.y(), dir.x())) < kPi / 4.0;
  const FollowUp rise = [&](Lesson& l) { return riseOff(l, dir); };
  const FollowUp back = [&](Lesson& l) { return backOff(l, dir, hand.orientation); };
  const FollowUp& usual = robot_side ? rise : back;
  const FollowUp& other = robot_side ? back : rise;
  // When neither leaves the scene standing -- a cup set down upright on the middle part with
  // the bottle on the right one: rising off it turns the hand down with the wrist through
  // the bottle, backing off brings the forearm onto it -- the hand rises level until the
  // wrist is over everything and turns down only there
  const FollowUp high = [&](Lesson& l) { return riseHigh(l); };
  // the usual way when it goes, else the other, else straight up; the usual one when none does
  const FollowUp& way_off = h.rehearse(usual) ? usual : h.rehearse(other) ? other : h.rehearse(high) ? high : usual;
  return way_off(h);
}

std::optional<std::string> performSetDownBySide(Lesson& h, const SkillStep& step) {
  return placeBySide(h, step.object(), step.target(), step.use.upright);
}

std::string checkSetDownBySide(const scenario::SkillUse& use) {
  return use.target == 0 ? "a set-down needs the 'target' argument it goes onto" : "";
}

}  // namespace octamp::sim
