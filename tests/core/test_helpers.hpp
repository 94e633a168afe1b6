#pragma once
// Small helpers shared by the planner tests: load files from the source tree.
#include <string>
#include <utility>
#include <vector>

#include "core/pddl/parser.hpp"
#include "core/planning/search.hpp"
#include "core/scenario/scenario_spec.hpp"

namespace octamp::test {

inline std::string source_path(const std::string& rel) { return std::string(OCTAMP_SOURCE_DIR) + "/" + rel; }

inline pddl::Domain domain_file(const std::string& rel) { return pddl::load_domain(source_path(rel)); }

inline pddl::Problem problem_file(const std::string& rel, const pddl::Domain& d) {
  return pddl::load_problem(source_path(rel), d);
}

/// Every initial state of a task's scenario as a problem text, named `tag`-i (or `tag` alone
/// when `numbered` is false), in the scenario's order.
inline std::vector<std::string> task_state_problems(const std::string& task, const std::string& tag, bool numbered = true) {
  const auto spec = scenario::load_task_scenario(task, OCTAMP_SOURCE_DIR);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < spec.initial_states.size(); ++i)
    out.push_back(scenario::problem_text(spec, spec.initial_states[i].atoms, numbered ? tag + "-" + std::to_string(i) : tag));
  return out;
}

/// The optimal searches whose costs the tests compare with a reference: A* with h^max, LM-cut in
/// each of its ways of charging conditional effects (the default per action), and blind.
inline std::vector<std::pair<std::string, planning::SearchConfig>> optimal_search_configs() {
  using planning::HeuristicKind;
  using planning::LmCutConditionalEffects;
  using planning::SearchAlgorithm;
  return {
      {"hmax", {SearchAlgorithm::AStar, HeuristicKind::HMax, {}}},
      {"lmcut (default: per action)", {SearchAlgorithm::AStar, HeuristicKind::LmCut, {}}},
      {"lmcut-best-of-both", {SearchAlgorithm::AStar, HeuristicKind::LmCut, {}, LmCutConditionalEffects::BestOfBoth}},
      {"lmcut-context", {SearchAlgorithm::AStar, HeuristicKind::LmCut, {}, LmCutConditionalEffects::ContextSplitting}},
      {"blind", {SearchAlgorithm::AStar, HeuristicKind::Blind, {}}},
  };
}

}  // namespace octamp::test
