#pragma once
// A skill of the teacher: a way a person moves objects with their hand (grasp from above,
// grasp by the side, set down from above, set down by the side, pour), performed for one plan
// step. Which skill serves which operator, and with which arguments, is declared per task in
// the scenario file (`teacher`); the skills themselves know no operator names.

#include <optional>
#include <string>
#include <vector>

#include "core/scenario/scenario_spec.hpp"
#include "core/schema/symbolic_action.hpp"
#include "sim/teaching/lesson.hpp"

namespace octamp::sim {

/// One plan step as a skill sees it: the action, the skill declared for it, and the next
/// action with its declared skill (what a person knows the object is taken for).
struct SkillStep {
  const schema::SymbolicAction& action;
  const scenario::SkillUse& use;
  const schema::SymbolicAction* next = nullptr;   ///< null at the end of the plan
  const scenario::SkillUse* next_use = nullptr;   ///< null when there is no next action

  /// The argument the hand acts on. @throws std::invalid_argument when the action lacks it.
  [[nodiscard]] const std::string& object() const;
  /// The argument the object goes onto or into. @throws std::invalid_argument when none.
  [[nodiscard]] const std::string& target() const;
  /// The next action as a step of its own (its own next unknown), for rehearsing it.
  [[nodiscard]] std::optional<SkillStep> following() const;
  /// Whether the next action is performed with `skill`.
  [[nodiscard]] bool nextIs(const std::string& skill) const { return next_use != nullptr && next_use->skill == skill; }
};

/// A named skill: what it does with a step, and which declarations it accepts.
struct Skill {
  std::string name;
  std::optional<std::string> (*perform)(Lesson&, const SkillStep&);
  /// "" when `use` is a declaration this skill can perform, else what is wrong with it.
  std::string (*check)(const scenario::SkillUse& use);
};

/// Every skill the teacher has, by name.
[[nodiscard]] const std::vector<Skill>& teacherSkills();
/// The skill of that name, or nullptr.
[[nodiscard]] const Skill* findSkill(const std::string& name);

}  // namespace octamp::sim
