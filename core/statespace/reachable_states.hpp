#pragma once
// A task's initial states as data: every state the domain's actions reach from one valid
// state, kept where the stated atoms hold (for pouring: the hand empty and the water still in
// the bottle). What a person would draw by hand follows from the domain this way, and a
// changed scene (a fourth box, a third cup) gets its states without code.

#include <cstddef>
#include <string>
#include <vector>

#include "core/pddl/ast.hpp"
#include "core/statespace/initial_states.hpp"

namespace octamp::statespace {

/// Which reachable states count as initial states: every atom of `hold` is true and every
/// atom of `hold_not` false ("(in hand air)" form, lower-case).
struct StateFilter {
  std::vector<std::string> hold;
  std::vector<std::string> hold_not;
};

/// The distinct states reachable from `from`'s :init (its goal is ignored), as sets of true
/// atoms: the basic facts, derived ones left out, with the init's atoms of predicates no action
/// changes kept in every state. Sorted by their atom lists, so the order (and with it which
/// state a seed draws) depends on the states alone, not on how the grounder numbers facts.
/// @throws std::length_error when more than `max_reachable` states are reachable.
[[nodiscard]] std::vector<SymbolicState> reachable_states(const pddl::Domain& domain, const pddl::Problem& from,
                                                          const StateFilter& filter,
                                                          std::size_t max_reachable = 1'000'000);

}  // namespace octamp::statespace
