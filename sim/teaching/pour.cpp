#include "sim/teaching/pour.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/control/scripted.hpp"

namespace octamp::sim {

/// Pours the held bottle into the cup: the first way that, in rehearsal, gets the water into
/// the cup (a person sees where the stream goes and corrects the next try), the usual one
/// when none does.
std::optional<std::string> pour(Lesson& h, const std::string& cup, const std::string& bottle) {
  // The last three turn the hand on the way. A bottle taken from the right part for a cup on
  // the left one is held with the hand pointing 60 degrees to the left (the corridor over the
  // middle part is where a third vessel stands); carried over as taken, the hand comes to the
  // cup pointing outwards with the wrist so near the shoulder that the elbow runs out (A4 at
  // its limit) in all five ways above. Turned 30 degrees towards the cup, the wrist (18 cm
  // behind the pads) comes from 0.40 m to 0.57 m from the robot's axis for a cup at the
  // part's centre, and the forearm, which then lies over the middle part, passes over the
  // vessel there only with the mouth 7 cm over the rim; from that height the stream carries
  // on further, so the mouth stays 6 cm short of the cup's axis instead of the usual 4 cm
  const std::vector<PourWay> ways{{0.13, 0.03},
                                  {0.16, 0.03},
                                  {0.13, 0.05},
                                  {0.10, 0.03},
                                  {0.16, 0.05},
                                  {0.13, 0.07, 0.06, kPi / 6.0},
                                  {0.13, 0.08, 0.06, kPi / 6.0},
                                  {0.13, 0.07, 0.06, kPi / 4.0}};
  for (const PourWay& way : ways)
    if (h.rehearse([&](Lesson& l) { return pourAndSee(l, cup, bottle, way); })) return pourWith(h, cup, bottle, way);
  return pourWith(h, cup, bottle, ways.front());
}

/// Pours and looks where the water went: into the cup, as the task says it must.
std::optional<std::string> pourAndSee(Lesson& h, const std::string& cup, const std::string& bottle, const PourWay& way) {
  if (auto e = pourWith(h, cup, bottle, way)) return e;
  h.robot().wait(h.world(), 0.4);
  try {
    const auto facts = h.scene().readFacts(h.world());
    if (std::find(facts.begin(), facts.end(), "(in " + cup + " water)") == facts.end()) return "the water missed";
  } catch (const std::exception& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

/// Pours in one way `way`: carries the bottle beside the cup, then tilts it (pourInto).
std::optional<std::string> pourWith(Lesson& h, const std::string& cup, const std::string& bottle_name, const PourWay& way) {
  // carry the bottle high over whatever stands between (the pour's own transfer is a straight
  // line at pouring height, which from the far part sweeps the bottle through the middle one)
  // to beside the cup, on the side the hand faces it from, then pour
  const Pose hand = h.tcp();
  const int bottle = h.body(bottle_name);
  const Eigen::Vector3d c = h.world().bodyPose(h.body(cup)).position;
  const Eigen::Vector3d b = h.world().bodyPose(bottle).position;
  const Eigen::Vector3d taken = hand.orientation * Eigen::Vector3d::UnitZ();
  const double off = std::remainder(std::atan2(c.y() - b.y(), c.x() - b.x()) - std::atan2(taken.y(), taken.x()), 2.0 * kPi);
  const double heading = std::copysign(std::min(way.turn, std::abs(off)), off);
  // turned about the vertical through the pads, the upright bottle turns about its own axis
  const Eigen::Quaterniond over = Eigen::Quaterniond(Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ())) * hand.orientation;
  Eigen::Vector3d ahead = over * Eigen::Vector3d::UnitZ();
  ahead.z() = 0.0;
  ahead.normalize();
  const double towards = ahead.dot(c - b) >= 0.0 ? 1.0 : -1.0;
  const Eigen::Vector3d beside = c - towards * way.beside * ahead;
  // as carryTo: a hand's width over everything, or (felt in rehearsal) the least clearance
  const double hand_above_bottom = hand.position.z() - h.world().worldBoundingBox(bottle).min().z();
  const auto carry = [&](Lesson& l, double clearance) -> std::optional<std::string> {
    const double high = std::max(hand.position.z(), l.safeHeight(bottle, hand_above_bottom, clearance));
    if (auto e = l.go({Eigen::Vector3d(hand.position.x(), hand.position.y(), high), hand.orientation}, "carry up")) return e;
    return l.go({Eigen::Vector3d(beside.x(), beside.y(), high), over}, "carry over");
  };
  const double clearance =
      h.rehearse([&](Lesson& l) { return carry(l, kCarryClearance); }) ? kCarryClearance : kMinCarryClearance;
  if (auto e = carry(h, clearance)) return e;
  PourConfig config;
  config.mouth_clearance = way.clearance;
  config.lead = way.lead;
  const ScriptResult r = pourInto(h.world(), h.robot(), h.scene().spec().object(cup).body, config);
  if (!r.ok) return r.failure;
  return std::nullopt;
}

std::optional<std::string> performPour(Lesson& h, const SkillStep& step) { return pour(h, step.target(), step.object()); }

std::string checkPour(const scenario::SkillUse& use) { return use.target == 0 ? "a pour needs the 'target' argument it pours into" : ""; }

}  // namespace octamp::sim
