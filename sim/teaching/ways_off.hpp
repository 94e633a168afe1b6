#pragma once
// Skill part: the ways a hand leaves a vessel it has just let go of (rise off it, back off
// along the approach, rise level over everything), which the side set-down chooses from in
// rehearsal.

#include <optional>
#include <string>
#include <vector>

#include "sim/teaching/skill.hpp"

namespace octamp::sim {

/// Leaves a vessel just let go of: the open fingers (11 cm apart round a 7.4 cm cup) rise
/// straight off it, and the hand turns down again over the part.
std::optional<std::string> riseOff(Lesson& h, const Eigen::Vector3d& dir);

/// Leaves a vessel just let go of: the open fingers rise straight off it and on up, the hand
/// still level, until the wrist is over everything on the table, and only there turn down.
std::optional<std::string> riseHigh(Lesson& h);

/// Leaves a vessel just let go of by backing the hand, held at `orientation`, off along its
/// approach `dir`, then up.
std::optional<std::string> backOff(Lesson& h, const Eigen::Vector3d& dir, const Eigen::Quaterniond& orientation);

}  // namespace octamp::sim
