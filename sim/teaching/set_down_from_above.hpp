#pragma once
// Skill: setting a held object down from above onto a part, a box, another cup or the bottle:
// carried over what stands in the way, lowered until it is felt to rest, let go, hand up.

#include <optional>
#include <string>
#include <vector>

#include "sim/teaching/skill.hpp"

namespace octamp::sim {

/// Sets the held object's lowest point down on `support`'s top, centred on it, from above.
/// `origin_above_top`, when given, is where the held object's origin comes to rest above the
/// support's top instead of its lowest point touching it (a cup covering the bottle).
std::optional<std::string> placeOnto(Lesson& h, const std::string& object, const std::string& support,
                                     std::optional<double> origin_above_top = std::nullopt);

/// The skill "set-down-from-above": the object onto `target`; `rest` "over-neck" lowers a
/// cup over the bottle's neck until its floor rests on the mouth.
std::optional<std::string> performSetDownFromAbove(Lesson& h, const SkillStep& step);
std::string checkSetDownFromAbove(const scenario::SkillUse& use);

}  // namespace octamp::sim
