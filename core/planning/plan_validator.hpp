#pragma once
// Checks a plan against the lifted domain and problem, independently of the grounder and
// the search: each step's action must exist, its arguments must be objects of the right
// types, its precondition must hold; after the last step the goal must hold.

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
};

[[nodiscard]] ValidationResult validate_plan(const pddl::Domain& d, const pddl::Problem& p,
                                             const std::vector<PlanStep>& plan);

/// Parses a plan file in the common form ("(act a b)" per line, ';' comments).
/// @throws pddl::PddlError with file and line on malformed lines.
[[nodiscard]] std::vector<PlanStep> parse_plan(const std::string& text, const std::string& file);

/// Writes a plan in the form VAL and Fast Downward read, ending "; cost = N (unit cost)".
[[nodiscard]] std::string format_plan(const std::vector<PlanStep>& plan);

}  // namespace octamp::planning
