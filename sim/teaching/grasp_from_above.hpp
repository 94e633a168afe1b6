#pragma once
// Skill: grasping from above (boxes by their middle; vessels by the rim; upside-down cups by
// their bottom, which faces up), then lifting to carry height.

#include <optional>
#include <string>
#include <vector>

#include "sim/teaching/skill.hpp"

namespace octamp::sim {

/// Top pick: over the object, straight down, close, lift to carry height. A vessel is taken
/// `grasp_below_top` under its top; `lift_speed` > 0 lifts it clear of its support slowly first.
std::optional<std::string> pickFromAbove(Lesson& h, const std::string& object, double grasp_below_top, double lift_speed);

/// The skill "grasp-from-above": `grip` says where the pads close on a vessel ("rim", the
/// default; "bottom" of an upside-down cup; "over-neck": the band of a covering cup above the
/// bottle's neck), `lift_clear` lifts it slowly off what it rests on first.
std::optional<std::string> performGraspFromAbove(Lesson& h, const SkillStep& step);
std::string checkGraspFromAbove(const scenario::SkillUse& use);

}  // namespace octamp::sim
