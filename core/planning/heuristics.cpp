#include "core/planning/heuristics.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/planning/lmcut.hpp"
#include "core/planning/relaxation.hpp"

namespace octamp::planning {

std::string to_string(HeuristicKind k) {
  switch (k) {
    case HeuristicKind::Blind: return "blind";
    case HeuristicKind::HMax: return "hmax";
    case HeuristicKind::LmCut: return "lmcut";
    case HeuristicKind::FF: return "ff";
    case HeuristicKind::Auto: return "auto";
  }
  return "?";
}

HeuristicKind resolve_heuristic(HeuristicKind kind, const GroundTask& task) {
  if (kind != HeuristicKind::Auto) return kind;
  return task.num_actions() > kAutoLmCutFromActions ? HeuristicKind::LmCut : HeuristicKind::HMax;
}

HeuristicKind heuristic_from_string(const std::string& s) {
  if (s == "blind") return HeuristicKind::Blind;
  if (s == "hmax") return HeuristicKind::HMax;
  if (s == "lmcut") return HeuristicKind::LmCut;
  if (s == "ff") return HeuristicKind::FF;
  if (s == "auto") return HeuristicKind::Auto;
  throw std::invalid_argument("unknown heuristic '" + s + "' (expected blind, hmax, lmcut, ff or auto)");
}

namespace {

using detail::kInf;
using detail::RelaxationHeuristic;
using detail::RelaxedExploration;

/// 0 in goal states, else the cheapest action's cost (as in Fast Downward: 1 for unit-cost
/// tasks, 0 when some action is free, so it stays admissible with zero-cost actions).
class BlindHeuristic final : public Heuristic {
 public:
  explicit BlindHeuristic(const GroundTask& t) : t_(t) {
    for (const auto& a : t.actions) min_cost_ = std::min(min_cost_, a.cost);
    if (t.actions.empty()) min_cost_ = 1;
  }
  int compute(const std::uint64_t* s) override { return is_goal(t_, s) ? 0 : min_cost_; }
  [[nodiscard]] bool admissible() const override { return true; }

 private:
  const GroundTask& t_;
  int min_cost_ = kInf;
};

/// The cost of the dearest goal atom in the relaxation.
class HMaxHeuristic final : public RelaxationHeuristic {
 public:
  explicit HMaxHeuristic(const GroundTask& t) : RelaxationHeuristic(t) {}
  int compute(const std::uint64_t* s) override {
    ex_.run(s, t_.num_facts(), base_cost_, RelaxedExploration::Aggregation::Max, /*stop_at_goal=*/true);
    return ex_.cost(rt_.goal_fact);
  }
  [[nodiscard]] bool admissible() const override { return true; }
};

/// The cost of a relaxed plan from h^add best supporters, each action counted once.
class FFHeuristic final : public RelaxationHeuristic {
 public:
  explicit FFHeuristic(const GroundTask& t)
      : RelaxationHeuristic(t), marked_(rt_.ops_of_owner.size()), marked_op_(rt_.ops.size()),
        seen_(static_cast<std::size_t>(rt_.num_facts)) {}
  int compute(const std::uint64_t* s) override {
    ex_.run(s, t_.num_facts(), base_cost_, RelaxedExploration::Aggregation::Sum, /*stop_at_goal=*/true);
    if (ex_.cost(rt_.goal_fact) == kInf) return kInf;
    std::fill(marked_.begin(), marked_.end(), false);
    std::fill(marked_op_.begin(), marked_op_.end(), false);
    std::fill(seen_.begin(), seen_.end(), false);
    int h = 0;
    stack_.assign(1, rt_.goal_fact);
    while (!stack_.empty()) {
      const int f = stack_.back();
      stack_.pop_back();
      if (seen_[static_cast<std::size_t>(f)]) continue;
      seen_[static_cast<std::size_t>(f)] = true;
      const int o = ex_.supporter(f);
      if (o < 0 || marked_op_[static_cast<std::size_t>(o)]) continue;
      marked_op_[static_cast<std::size_t>(o)] = true;
      for (int p : rt_.ops[static_cast<std::size_t>(o)].pre) stack_.push_back(p);
      // an action is counted once, however many of its effects the relaxed plan uses
      const int owner = rt_.ops[static_cast<std::size_t>(o)].owner;
      if (marked_[static_cast<std::size_t>(owner)]) continue;
      marked_[static_cast<std::size_t>(owner)] = true;
      h += base_cost_[static_cast<std::size_t>(o)];
    }
    return h;
  }
  [[nodiscard]] bool admissible() const override { return false; }

 private:
  std::vector<char> marked_;     // per action
  std::vector<char> marked_op_;  // per relaxed operator
  std::vector<char> seen_;
  std::vector<int> stack_;
};

}  // namespace

std::unique_ptr<Heuristic> make_heuristic(HeuristicKind kind, const GroundTask& task, LmCutConditionalEffects lmcut) {
  switch (kind) {
    case HeuristicKind::Blind: return std::make_unique<BlindHeuristic>(task);
    case HeuristicKind::HMax: return std::make_unique<HMaxHeuristic>(task);
    case HeuristicKind::LmCut: return detail::make_lmcut(task, lmcut);
    case HeuristicKind::FF: return std::make_unique<FFHeuristic>(task);
    case HeuristicKind::Auto: return make_heuristic(resolve_heuristic(kind, task), task, lmcut);
  }
  throw std::invalid_argument("unknown heuristic kind");
}

}  // namespace octamp::planning
