#pragma once
// Every valid symbolic initial state of the stacking and pouring tasks, and seeded draws
// from them. A state is the set of true object-centered atoms, as in a PDDL :init.
//   stacking: the boxes whiteb, blueb, greenb in ordered stacks over tablel, tablem, tabler
//             (60 states); hand empty.
//   pouring:  the bottle (with water) upright on a part; each cup upright or upside down on a
//             free part, or one cup upside down covering the bottle, or the two cups nested
//             upside down on one free part (60 states); hand empty.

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

[[nodiscard]] const TaskObjects& stacking_objects();
[[nodiscard]] const TaskObjects& pouring_objects();

[[nodiscard]] std::vector<SymbolicState> enumerate_stacking_states();
[[nodiscard]] std::vector<SymbolicState> enumerate_pouring_states();

/// Enumerates the states of "stacking" or "pouring". @throws std::invalid_argument otherwise.
[[nodiscard]] std::vector<SymbolicState> enumerate_states(const std::string& task);
[[nodiscard]] const TaskObjects& task_objects(const std::string& task);

/// Deterministic draw: the same seed picks the same state on every platform.
[[nodiscard]] const SymbolicState& draw_state(const std::vector<SymbolicState>& states, std::uint64_t seed);

/// A complete PDDL problem text for `state`, embedding `goal_section` ("(:goal ...)").
[[nodiscard]] std::string problem_text(const TaskObjects& objects, const SymbolicState& state,
                                       const std::string& goal_section, const std::string& name);

}  // namespace octamp::statespace
