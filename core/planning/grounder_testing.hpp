#pragma once
// The grounder's fixpoint modes, for its tests and benchmarks: ground() picks the mode itself,
// and a caller that chose one would only change how long grounding takes, never the task.
// Not part of octamp's API (not installed; it may change at will).

#include "core/planning/grounder.hpp"

namespace octamp::planning::detail {

/// How relaxed reachability reaches its fixpoint. All modes give the same task, down to the
/// order of its actions, conditional effects and axioms (that order decides the search's
/// tie-breaks, hence which of several optimal plans is found). A naive round enumerates every
/// rule against all facts reached so far; a semi-naive step joins each rule with one new fact.
struct Fixpoint {
  enum class Mode {
    Auto,         ///< what ground() does: naive rounds until switching is cheaper even if the next round were the last
    Naive,        ///< naive rounds to the end (the tests' reference)
    SwitchAfter,  ///< `switch_after` naive rounds, then semi-naive (a task needing fewer stays naive)
  };
  Mode mode = Mode::Auto;
  int switch_after = 0;  ///< SwitchAfter only; 0: semi-naive from the initial state

  [[nodiscard]] static Fixpoint automatic() { return {}; }
  [[nodiscard]] static Fixpoint naive() { return {Mode::Naive, 0}; }
  [[nodiscard]] static Fixpoint semi_naive() { return {Mode::SwitchAfter, 0}; }
  [[nodiscard]] static Fixpoint switching_after(int naive_rounds) { return {Mode::SwitchAfter, naive_rounds}; }
};

/// What a fixpoint did, so that tests can pin where Auto switches.
struct FixpointTrace {
  int naive_rounds = 0;     ///< rounds run naively, the last one (which found nothing) included when it never switched
  bool semi_naive = false;  ///< whether it went on semi-naively
};

/// ground() with the fixpoint in `mode`; fills `trace` when given.
/// @throws std::invalid_argument for a negative `switch_after`, and as ground().
[[nodiscard]] GroundTask ground(const pddl::Domain& domain, const pddl::Problem& problem, Fixpoint mode,
                                FixpointTrace* trace = nullptr);

}  // namespace octamp::planning::detail
