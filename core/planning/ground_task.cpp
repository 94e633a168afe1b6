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

bool GroundTask::is_unit_cost() const {
  return std::all_of(actions.begin(), actions.end(), [](const GroundAction& a) { return a.internal || a.cost == 1; });
}

bool is_applicable(const GroundAction& a, const std::uint64_t* s) {
  for (int f : a.pre)
    if (!StateLayout::test(s, f)) return false;
  for (int f : a.pre_neg)
    if (StateLayout::test(s, f)) return false;
  return true;
}

bool triggers(const ConditionalEffect& e, const std::uint64_t* s) {
  for (int f : e.pre)
    if (!StateLayout::test(s, f)) return false;
  for (int f : e.pre_neg)
    if (StateLayout::test(s, f)) return false;
  return true;
}

void apply(const GroundAction& a, const std::uint64_t* before, std::uint64_t* after) {
  for (int f : a.del) StateLayout::reset(after, f);
  if (a.conditional.empty()) {
    for (int f : a.add) StateLayout::set(after, f);
    return;
  }
  for (const auto& e : a.conditional)
    if (triggers(e, before))
      for (int f : e.del) StateLayout::reset(after, f);
  for (int f : a.add) StateLayout::set(after, f);
  for (const auto& e : a.conditional)
    if (triggers(e, before))
      for (int f : e.add) StateLayout::set(after, f);
}

void apply(const GroundAction& a, std::uint64_t* s) {
  if (a.conditional.empty()) {
    apply(a, s, s);  // no condition reads the state, so in place is the same
    return;
  }
  std::vector<const ConditionalEffect*> fired;
  for (const auto& e : a.conditional)
    if (triggers(e, s)) fired.push_back(&e);
  for (int f : a.del) StateLayout::reset(s, f);
  for (const auto* e : fired)
    for (int f : e->del) StateLayout::reset(s, f);
  for (int f : a.add) StateLayout::set(s, f);
  for (const auto* e : fired)
    for (int f : e->add) StateLayout::set(s, f);
}

bool is_goal(const GroundTask& t, const std::uint64_t* s) {
  for (int f : t.goal_pos)
    if (!StateLayout::test(s, f)) return false;
  for (int f : t.goal_neg)
    if (StateLayout::test(s, f)) return false;
  return true;
}

}  // namespace octamp::planning
