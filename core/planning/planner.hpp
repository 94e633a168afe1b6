#pragma once
// The planner as one call: parse -> ground -> search, timed per phase. This is what the
// `octamp plan` command and the experiments call.

#include <cstdint>
#include <string>
#include <vector>

#include "core/pddl/ast.hpp"
#include "core/planning/plan_validator.hpp"
#include "core/planning/search.hpp"

namespace octamp::planning {

/// Wall-clock seconds per phase.
struct PhaseTimes {
  double parse = 0.0;
  double ground = 0.0;
  double search = 0.0;
  [[nodiscard]] double total() const { return parse + ground + search; }
};

/// Result of planning one problem.
struct PlanningOutcome {
  SearchStatus status = SearchStatus::LimitReached;
  std::vector<PlanStep> plan;
  std::int64_t cost = 0;   ///< sum of the plan's action costs
  bool unit_cost = true;   ///< every action of the task costs 1 (how the plan file names its cost)
  std::uint64_t peak_search_memory_bytes = 0;
  HeuristicKind heuristic = HeuristicKind::Blind;  ///< the one the search used (auto resolved)
  SearchStatistics stats;
  PhaseTimes times;
  int num_facts = 0;
  int num_actions = 0;
  std::string limit_hit;
  /// the domain's then the problem's (constructs read without their declared requirement):
  /// the planner planned them as declared, the caller shows them so the files can be fixed
  std::vector<pddl::PddlWarning> warnings;
};

/// Plans an already parsed problem (times.parse stays 0).
[[nodiscard]] PlanningOutcome plan_problem(const pddl::Domain& domain, const pddl::Problem& problem,
                                           const SearchConfig& config);

/// Parses the texts (file names for messages) and plans. @throws pddl::PddlError on bad input.
[[nodiscard]] PlanningOutcome plan_texts(const std::string& domain_text, const std::string& domain_file,
                                         const std::string& problem_text, const std::string& problem_file,
                                         const SearchConfig& config);

}  // namespace octamp::planning
