#pragma once
// Skill: grasping a vessel by its side through a free corridor, with the wrist roll and
// corridor chosen in rehearsal together with what the vessel is taken for (the next action).

#include <optional>
#include <string>
#include <vector>

#include "sim/teaching/skill.hpp"

namespace octamp::sim {

/// Side pick along corridor `yaw` with wrist roll `roll`, the pads `height_above_table` over
/// the object's bottom: in level beside it, close, lift.
std::optional<std::string> pickBySideWith(Lesson& h, const std::string& object, double yaw, double roll, double height_above_table);

/// The skill "grasp-by-side": the height on the wall and the corridors' order come from what
/// follows (turned over next: held low; poured next: facing the cup; set down next: from the
/// side away from where it goes), and the pick is rehearsed with the next action.
std::optional<std::string> performGraspBySide(Lesson& h, const SkillStep& step);
std::string checkGraspBySide(const scenario::SkillUse& use);

}  // namespace octamp::sim
