#include "sim/teaching/ways_off.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/control/scripted.hpp"

namespace octamp::sim {

/// Leaves a vessel just let go of: the open fingers (11 cm apart round a 7.4 cm cup) rise
/// straight off it, and the hand turns down again over the part.
std::optional<std::string> riseOff(Lesson& h, const Eigen::Vector3d& dir) {
  const Pose now = h.tcp();
  if (auto e = h.go({now.position + Eigen::Vector3d(0, 0, 0.06), now.orientation}, "retreat")) return e;
  const Eigen::Vector3d over(now.position.x() + 0.06 * dir.x(), now.position.y() + 0.06 * dir.y(), h.config().free_height);
  // the wrist a half turn in the hand has wound up (A3 and A5 near their limits) turns down
  // only by the controller's joint-space detour, a swing of the open hand high over the
  // robot that takes longer than the usual 8 s; it is given the player's 20 s
  return h.go({over, topDownOrientation(h.centredWristYaw())}, "clear", 2.5);
}

/// Leaves a vessel just let go of: the open fingers rise straight off it and on up, the hand
/// still level, until the wrist is over everything on the table, and only there turn down.
std::optional<std::string> riseHigh(Lesson& h) {
  const Pose now = h.tcp();
  if (auto e = h.go({now.position + Eigen::Vector3d(0, 0, 0.06), now.orientation}, "retreat")) return e;
  // nothing held: 12 cm over the tallest thing on the table
  const Eigen::Vector3d high(now.position.x(), now.position.y(), std::max(h.config().free_height, h.safeHeight(-1, 0.0, 0.12)));
  if (auto e = h.go({high, now.orientation}, "rise")) return e;
  return h.go({high, topDownOrientation(h.centredWristYaw())}, "clear", 2.5);
}

/// Leaves a vessel just let go of by backing the hand, held at `orientation`, off along its
/// approach `dir`, then up.
std::optional<std::string> backOff(Lesson& h, const Eigen::Vector3d& dir, const Eigen::Quaterniond& orientation) {
  const Eigen::Vector3d back = h.tcp().position - (0.10 + h.jitter(0.01)) * dir;
  if (auto e = h.go({back, orientation}, "retreat")) return e;
  return h.go({Eigen::Vector3d(back.x(), back.y(), std::max(back.z() + 0.08, h.config().free_height)), orientation},
            "clear");
}

}  // namespace octamp::sim
