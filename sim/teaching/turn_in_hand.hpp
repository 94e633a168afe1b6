#pragma once
// Skill part: turning a vessel over in the hand. A vessel held by its side shows no
// orientation in the predicates, so turning a cup over is this roll of the hand about the
// (horizontal) approach axis between a side grasp and a side set-down.

#include <optional>
#include <string>

#include "sim/teaching/lesson.hpp"

namespace octamp::sim {

/// How a vessel is turned in the hand before it is set down.
struct Turn {
  double angle = 0.0;  ///< roll about the approach axis, rad (0: no turn)
  double lift = 0.12;  ///< pad height over the part while turning, m
  double yaw = 0.0;    ///< turn of the hand about the vertical on the way to the part, rad
};

/// Lifts the hand to `turn.lift` over `part` and rolls the held vessel by `turn.angle`, at most
/// a quarter turn per motion; nothing when the angle is 0.
std::optional<std::string> turnInHand(Lesson& h, const std::string& object, const std::string& part, const Turn& turn);

}  // namespace octamp::sim
