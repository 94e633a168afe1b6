#pragma once
// Symbolic initial states and seeded draws from them. A state is the set of true
// object-centered atoms, as in a PDDL :init. Which states a task has is data: the scenario
// file names them (reachable_states.hpp enumerates them from the domain).

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace octamp::statespace {

/// A task's objects with their PDDL types, in declaration order.
struct TaskObjects {
  std::string domain;
  std::vector<std::pair<std::string, std::string>> objects;  ///< (name, type)
};

/// True atoms of one initial state, sorted, e.g. "(on tablem whiteb)".
struct SymbolicState {
  std::vector<std::string> atoms;
  friend bool operator==(const SymbolicState&, const SymbolicState&) = default;
  [[nodiscard]] bool contains(const std::string& atom) const;
};

/// Deterministic draw: the same seed picks the same state on every platform.
[[nodiscard]] const SymbolicState& draw_state(const std::vector<SymbolicState>& states, std::uint64_t seed);

/// A complete PDDL problem text for `state`, embedding `goal_section` ("(:goal ...)").
[[nodiscard]] std::string problem_text(const TaskObjects& objects, const SymbolicState& state,
                                       const std::string& goal_section, const std::string& name);

}  // namespace octamp::statespace
