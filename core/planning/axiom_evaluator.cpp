#include "core/planning/axiom_evaluator.hpp"

namespace octamp::planning {

AxiomEvaluator::AxiomEvaluator(const GroundTask& task)
    : task_(&task), rules_with_pre_(static_cast<std::size_t>(task.num_facts())), unsat_(task.axioms.size()) {
  for (std::size_t i = 0; i < task.axioms.size(); ++i) {
    if (strata_.empty() || task.axioms[strata_.back().first].stratum != task.axioms[i].stratum)
      strata_.emplace_back(i, i);
    strata_.back().second = i + 1;
    for (int f : task.axioms[i].pre) rules_with_pre_[static_cast<std::size_t>(f)].push_back(static_cast<int>(i));
  }
}

void AxiomEvaluator::evaluate_strata(std::uint64_t* s) {
  for (int f : task_->derived) StateLayout::reset(s, f);
  for (const auto& [begin, end] : strata_) {
    const int stratum = task_->axioms[begin].stratum;
    queue_.clear();
    auto derive = [&](int f) {
      if (StateLayout::test(s, f)) return;
      StateLayout::set(s, f);
      queue_.push_back(f);
    };
    // Negative body facts are basic or of lower strata, so they are final now; positive ones
    // of this stratum may still appear and are counted down as they do.
    // All counts first, against the state before this stratum derives anything, so that each
    // fact derived below is counted down exactly once.
    for (std::size_t i = begin; i < end; ++i) {
      const GroundAxiom& ax = task_->axioms[i];
      bool blocked = false;
      for (int f : ax.pre_neg) blocked = blocked || StateLayout::test(s, f);
      int missing = 0;
      for (int f : ax.pre) missing += StateLayout::test(s, f) ? 0 : 1;
      unsat_[i] = blocked ? -1 : missing;
    }
    for (std::size_t i = begin; i < end; ++i)
      if (unsat_[i] == 0) derive(task_->axioms[i].head);
    for (std::size_t k = 0; k < queue_.size(); ++k) {
      for (int i : rules_with_pre_[static_cast<std::size_t>(queue_[k])]) {
        const GroundAxiom& ax = task_->axioms[static_cast<std::size_t>(i)];
        if (ax.stratum != stratum || unsat_[static_cast<std::size_t>(i)] <= 0) continue;
        if (--unsat_[static_cast<std::size_t>(i)] == 0) derive(ax.head);
      }
    }
  }
}

}  // namespace octamp::planning
