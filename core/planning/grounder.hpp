#pragma once
// Lifted PDDL -> GroundTask, over the normalised task (normalizer.hpp). Prunes with static
// predicates (never changed by any action: their truth is fixed by the initial state) and
// with relaxed reachability (an action, a conditional or quantified effect and an axiom are
// kept only if their positive conditions can all become true ignoring deletes).

#include "core/pddl/ast.hpp"
#include "core/planning/ground_task.hpp"

namespace octamp::planning {

/// How relaxed reachability reaches its fixpoint. All give the same task, down to the order of
/// its actions, conditional effects and axioms (that order decides the search's tie-breaks,
/// hence which of several optimal plans is found). A naive round enumerates every rule against
/// all facts reached so far; a semi-naive step joins each rule with one new fact.
enum class Fixpoint {
  Auto,       ///< naive rounds while one costs less than setting up the joins, then semi-naive
  SemiNaive,  ///< semi-naive from the initial state on
  Naive,      ///< naive rounds to the end (what octamp did before; the tests' reference)
};

/// Grounds `problem` over `domain`. @throws std::invalid_argument when the task is too large
/// to encode (an atom with more arguments than 64 bits can index); pddl::PddlError when a cost
/// function has no value in :init, the axioms cannot be stratified, or normalisation is too
/// large (normalize()).
[[nodiscard]] GroundTask ground(const pddl::Domain& domain, const pddl::Problem& problem,
                                Fixpoint fixpoint = Fixpoint::Auto);

/// ground() with `naive_rounds` naive rounds, then semi-naive (0: semi-naive from the start;
/// a task that needs fewer rounds stays naive): the switch Auto makes by cost, at a chosen
/// round, so that tests can check every way into the semi-naive continuation.
/// @throws std::invalid_argument for a negative `naive_rounds`, and as ground().
[[nodiscard]] GroundTask ground_switching_after(const pddl::Domain& domain, const pddl::Problem& problem,
                                                int naive_rounds);

}  // namespace octamp::planning
