#pragma once
// Skill: setting a vessel held by its side down on a part, upright or upside down (turned over
// in the hand first when it is held the other way up), and leaving it by a way off that leaves
// the scene standing.

#include <optional>
#include <string>
#include <vector>

#include "sim/teaching/skill.hpp"
#include "sim/teaching/turn_in_hand.hpp"

namespace octamp::sim {

std::optional<std::string> placeBySide(Lesson& h, const std::string& object, const std::string& part, bool want_upright);

/// placeBySide in one way `turn`: turn the vessel in the hand, carry it over the part, lower
/// it, let go and leave it by the first way off that leaves the scene standing.
std::optional<std::string> placeBySideWith(Lesson& h, const std::string& object, const std::string& part, const Turn& turn);

/// The skill "set-down-by-side": the vessel onto `target`, `upright` or upside down.
std::optional<std::string> performSetDownBySide(Lesson& h, const SkillStep& step);
std::string checkSetDownBySide(const scenario::SkillUse& use);

}  // namespace octamp::sim
