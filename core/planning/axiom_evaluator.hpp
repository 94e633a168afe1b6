#pragma once
// Derived predicates in a state: the facts a task's axioms derive from its basic facts,
// stratum by stratum, with negation as failure on lower strata (what Fast Downward's axiom
// evaluator computes). Within a stratum, a rule fires once all its positive facts are true,
// counted down as facts are derived, so an evaluation is linear in the size of the rules.

#include <cstdint>
#include <vector>

#include "core/planning/ground_task.hpp"

namespace octamp::planning {

/// Evaluates a task's axioms; owns its scratch buffers (not thread-safe), the task must outlive it.
class AxiomEvaluator {
 public:
  explicit AxiomEvaluator(const GroundTask& task);

  /// Replaces the derived facts of packed state `s` by those its basic facts imply.
  void evaluate(std::uint64_t* s) {
    if (!task_->axioms.empty()) evaluate_strata(s);  // inline: most tasks have no axioms
  }
  [[nodiscard]] bool empty() const { return task_->axioms.empty(); }

 private:
  void evaluate_strata(std::uint64_t* s);

  const GroundTask* task_;
  std::vector<std::pair<std::size_t, std::size_t>> strata_;  ///< [begin, end) of each stratum's axioms
  std::vector<std::vector<int>> rules_with_pre_;             ///< fact -> axioms with it as positive body fact
  std::vector<int> unsat_;
  std::vector<int> queue_;
};

}  // namespace octamp::planning
