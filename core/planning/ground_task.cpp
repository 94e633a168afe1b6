#include "core/planning/ground_task.hpp"

namespace octamp::planning {

std::string GroundAction::str() const {
  std::string s = "(" + name;
  for (const auto& a : args) s += " " + a;
  return s + ")";
}

int GroundTask::find_fact(const std::string& name) const {
  for (int i = 0; i < num_facts(); ++i)
    if (facts[static_cast<std::size_t>(i)] == name) return i;
  return -1;
}

bool is_applicable(const GroundAction& a, const std::uint64_t* s) {
  for (int f : a.pre)
    if (!StateLayout::test(s, f)) return false;
  for (int f : a.pre_neg)
    if (StateLayout::test(s, f)) return false;
  return true;
}

void apply(const GroundAction& a, std::uint64_t* s) {
  for (int f : a.del) StateLayout::reset(s, f);
  for (int f : a.add) StateLayout::set(s, f);
}

bool is_goal(const GroundTask& t, const std::uint64_t* s) {
  for (int f : t.goal_pos)
    if (!StateLayout::test(s, f)) return false;
  for (int f : t.goal_neg)
    if (StateLayout::test(s, f)) return false;
  return true;
}

}  // namespace octamp::planning
