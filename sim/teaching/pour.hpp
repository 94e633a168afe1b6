#pragma once
// Skill: pouring from the held bottle into a cup: carried beside the cup and tilted, the way
// chosen by where the stream goes in rehearsal.

#include <optional>
#include <string>
#include <vector>

#include "sim/teaching/skill.hpp"

namespace octamp::sim {

/// Where the bottle is brought beside the cup and how high its mouth ends over the rim.
struct PourWay {
  double beside = 0.13;     ///< m from the cup's axis to the hand, back along the approach
  double clearance = 0.03;  ///< m from the rim up to the mouth at full tilt
  double lead = 0.04;       ///< m the mouth stays short of the cup's axis (the stream carries on)
  /// rad the hand turns about the vertical on the carry, towards the line from the bottle to
  /// the cup (at most the angle to it): the upright bottle turns about its own axis
  double turn = 0.0;
};

/// Pours the held bottle into the cup: the first way that, in rehearsal, gets the water into
/// the cup (a person sees where the stream goes and corrects the next try), the usual one
/// when none does.
std::optional<std::string> pour(Lesson& h, const std::string& cup, const std::string& bottle);

/// Pours and looks where the water went: into the cup, as the task says it must.
std::optional<std::string> pourAndSee(Lesson& h, const std::string& cup, const std::string& bottle, const PourWay& way);

/// Pours in one way `way`: carries the bottle beside the cup, then tilts it (pourInto).
std::optional<std::string> pourWith(Lesson& h, const std::string& cup, const std::string& bottle_name, const PourWay& way);

/// The skill "pour": from the held `object` into `target`.
std::optional<std::string> performPour(Lesson& h, const SkillStep& step);
std::string checkPour(const scenario::SkillUse& use);

}  // namespace octamp::sim
