#pragma once
// Checks a plan against the lifted domain and problem, independently of the normaliser, the
// grounder and the search: each step's action must exist, its arguments must be objects of
// the right types, its precondition (any ADL formula, quantifiers over the problem's objects)
// must hold; its effects, conditional ones included, are decided in the state before the step;
// after the last step the goal must hold. The plan's cost is the sum of the steps' costs
// under (:metric minimize (total-cost)), else the number of steps.

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "core/pddl/ast.hpp"

namespace octamp::planning {

/// One plan step by name, e.g. {"pick-top", {"whiteb", "blueb"}}.
struct PlanStep {
  std::string action;
  std::vector<std::string> args;
  [[nodiscard]] std::string str() const;
  friend bool operator==(const PlanStep&, const PlanStep&) = default;
};

/// Result of validation; `message` says which step failed and why.
struct ValidationResult {
  bool valid = false;
  int failed_step = -1;  ///< 0-based, -1 when the plan is valid or the goal failed
  std::string message;
  std::int64_t cost = 0;  ///< of the steps checked (the whole plan when valid)
};

/// The lifted semantics the validator applies, step by step, on states written as sets of
/// ground atoms "(pred a b)". Used by the validator and by tests as an independent model.
/// States hold the derived atoms too: after every step they are recomputed from the basic
/// ones, stratum by stratum, each rule applied until nothing new follows.
class LiftedModel {
 public:
  using State = std::set<std::string>;
  /// `d` and `p` must outlive the model.
  LiftedModel(const pddl::Domain& d, const pddl::Problem& p);

  [[nodiscard]] State initial_state() const;
  /// Checks `step` in `s`: empty when it applies, else why not (unknown action, argument,
  /// type, or the first part of the precondition that fails).
  [[nodiscard]] std::string why_not_applicable(const PlanStep& step, const State& s) const;
  /// The successor of `s` under an applicable `step`.
  [[nodiscard]] State apply(const PlanStep& step, const State& s) const;
  /// The step's cost (1 without (:metric minimize (total-cost))).
  /// @throws pddl::PddlError when a cost function has no value in :init.
  [[nodiscard]] std::int64_t cost(const PlanStep& step) const;
  [[nodiscard]] bool goal_holds(const State& s) const;
  /// Every binding of every action to objects of its parameters' types, applicable or not.
  [[nodiscard]] std::vector<PlanStep> all_steps() const;

 private:
  [[nodiscard]] State with_derived(State s) const;

  const pddl::Domain& d_;
  const pddl::Problem& p_;
  std::vector<std::vector<const pddl::Axiom*>> strata_;  ///< the domain's axioms by stratum
};

[[nodiscard]] ValidationResult validate_plan(const pddl::Domain& d, const pddl::Problem& p,
                                             const std::vector<PlanStep>& plan);

/// Parses a plan file in the common form ("(act a b)" per line, ';' comments).
/// @throws pddl::PddlError with file and line on malformed lines.
[[nodiscard]] std::vector<PlanStep> parse_plan(const std::string& text, const std::string& file);

/// Writes a plan in the form VAL and Fast Downward read, ending "; cost = N (unit cost)" or,
/// when `unit_cost` is false, "; cost = N (general cost)".
[[nodiscard]] std::string format_plan(const std::vector<PlanStep>& plan, std::int64_t cost, bool unit_cost);
/// A unit-cost plan: its cost is its length.
[[nodiscard]] std::string format_plan(const std::vector<PlanStep>& plan);

}  // namespace octamp::planning
