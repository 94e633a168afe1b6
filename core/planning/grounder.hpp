#pragma once
// Lifted PDDL -> GroundTask, over the normalised task (normalizer.hpp). Prunes with static
// predicates (never changed by any action: their truth is fixed by the initial state) and
// with relaxed reachability (an action, a conditional or quantified effect and an axiom are
// kept only if their positive conditions can all become true ignoring deletes).

#include "core/pddl/ast.hpp"
#include "core/planning/ground_task.hpp"

namespace octamp::planning {

/// Grounds `problem` over `domain`. @throws std::invalid_argument when the task is too large
/// to encode (an atom with more arguments than 64 bits can index); pddl::PddlError when a cost
/// function has no value in :init, the axioms cannot be stratified, or normalisation is too
/// large (normalize()).
[[nodiscard]] GroundTask ground(const pddl::Domain& domain, const pddl::Problem& problem);

}  // namespace octamp::planning
