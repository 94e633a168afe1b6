#include "sim/teaching/skill.hpp"

#include <stdexcept>

#include "sim/teaching/grasp_by_side.hpp"
#include "sim/teaching/grasp_from_above.hpp"
#include "sim/teaching/pour.hpp"
#include "sim/teaching/set_down_by_side.hpp"
#include "sim/teaching/set_down_from_above.hpp"

namespace octamp::sim {

namespace {

const std::string& argument(const schema::SymbolicAction& a, int one_based, const char* role) {
  if (one_based < 1 || static_cast<std::size_t>(one_based) > a.args.size())
    throw std::invalid_argument("teacher: '" + a.str() + "' lacks argument " + std::to_string(one_based) + " (its " + role + ")");
  return a.args[static_cast<std::size_t>(one_based - 1)];
}

}  // namespace

const std::string& SkillStep::object() const { return argument(action, use.object, "object"); }

const std::string& SkillStep::target() const { return argument(action, use.target, "target"); }

std::optional<SkillStep> SkillStep::following() const {
  if (next == nullptr || next_use == nullptr) return std::nullopt;
  return SkillStep{*next, *next_use};
}

const std::vector<Skill>& teacherSkills() {
  static const std::vector<Skill> skills{
      {"grasp-from-above", &performGraspFromAbove, &checkGraspFromAbove},
      {"grasp-by-side", &performGraspBySide, &checkGraspBySide},
      {"set-down-from-above", &performSetDownFromAbove, &checkSetDownFromAbove},
      {"set-down-by-side", &performSetDownBySide, &checkSetDownBySide},
      {"pour", &performPour, &checkPour},
  };
  return skills;
}

const Skill* findSkill(const std::string& name) {
  for (const auto& s : teacherSkills())
    if (s.name == name) return &s;
  return nullptr;
}

}  // namespace octamp::sim
