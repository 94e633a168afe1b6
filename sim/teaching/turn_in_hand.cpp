#include "sim/teaching/turn_in_hand.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace octamp::sim {

std::optional<std::string> turnInHand(Lesson& h, const std::string& object, const std::string& part, const Turn& turn) {
  if (turn.angle == 0.0) return std::nullopt;
  const Pose hand = h.tcp();
  const Eigen::Vector3d up(hand.position.x(), hand.position.y(),
                           std::max(hand.position.z(), h.supportTop(part).z() + turn.lift));
  if (auto e = h.go({up, hand.orientation}, "lift to turn")) return e;
  // at most a quarter turn per motion, so the controller turns the way it is told
  const int steps = static_cast<int>(std::ceil(std::abs(turn.angle) / (kPi / 2.0 + 0.05)));
  for (int k = 1; k <= steps; ++k) {
    const Eigen::Quaterniond rolled =
        hand.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(turn.angle * k / steps, Eigen::Vector3d::UnitZ()));
    if (auto e = h.go({up, rolled}, "turn over")) return e;
  }
  return h.checkHeld(object, "turn over");
}

}  // namespace octamp::sim
