#include "core/statespace/initial_states.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/statespace/seed_mixing.hpp"

namespace octamp::statespace {

bool SymbolicState::contains(const std::string& a) const { return std::binary_search(atoms.begin(), atoms.end(), a); }

const SymbolicState& draw_state(const std::vector<SymbolicState>& states, std::uint64_t seed) {
  if (states.empty()) throw std::invalid_argument("draw_state: no states to draw from");
  return states[static_cast<std::size_t>(splitmix64(seed) % states.size())];
}

std::string problem_text(const TaskObjects& objects, const SymbolicState& state, const std::string& goal_section,
                         const std::string& name) {
  std::string s = "(define (problem " + name + ")\n  (:domain " + objects.domain + ")\n  (:objects";
  for (const auto& [n, t] : objects.objects) s += " " + n + " - " + t;
  s += ")\n  (:init";
  for (const auto& a : state.atoms) s += "\n    " + a;
  // the goal file may end in a comment: keep the closing paren on a line of its own
  s += ")\n  " + goal_section + "\n)\n";
  return s;
}

}  // namespace octamp::statespace
