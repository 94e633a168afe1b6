#pragma once
// The delete relaxation that h^max, LM-cut and h^FF share (heuristics.hpp says how it treats
// negative conditions, conditional effects and axioms): the relaxed task as operator lists and
// the exploration that gives its fact costs. Internal to the heuristics.

#include <bit>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/planning/ground_task.hpp"
#include "core/planning/heuristics.hpp"

namespace octamp::planning::detail {

inline constexpr int kInf = Heuristic::kInfinity;

/// The delete relaxation as operator lists, with two artificial facts: `true_fact`
/// (precondition of operators that have none) and `goal_fact` (added by an artificial
/// zero-cost goal operator whose preconditions are the goal atoms). An action with
/// conditional effects gives one operator for its unconditional adds and one per conditional
/// effect (precondition and condition together); they share the action as their `owner`, so
/// that LM-cut charges a cut to the action rather than to each effect (an application fires
/// all its effects at one price) and h^FF counts the action once.
///
/// A basic fact that some condition or the goal wants false gets a complement fact "not f",
/// true in a state where f is false and added by every operator that deletes f (and does not
/// add it back): the relaxation of the task in which both are kept, as Fast Downward's
/// translation to finite-domain variables keeps them. Dropping negative conditions instead
/// relaxes further and can say nothing: a goal of only negative literals (quantum-layout's ten
/// "(not (rcnot g))") would have h = 0 in every state, where the complements give LM-cut 10,
/// the optimal cost. Derived facts get no complement (no action deletes them; their negative
/// conditions stay dropped).
struct RelaxedTask {
  struct Op {
    std::vector<int> pre;
    std::vector<int> add;
    int cost = 1;
    int owner = 0;
  };
  std::vector<Op> ops;
  std::vector<std::vector<int>> pre_of;     ///< fact -> ops having it as precondition
  std::vector<std::vector<int>> achievers;  ///< fact -> ops adding it
  std::vector<std::vector<int>> ops_of_owner;
  /// (basic fact f, the relaxed fact "not f"), in the order of f
  std::vector<std::pair<int, int>> complements;
  int num_facts = 0;
  int true_fact = 0;
  int goal_fact = 0;
  int goal_op = 0;
  int max_cost = 0;
  bool one_op_per_owner = true;  ///< no conditional effects: operators are the actions

  explicit RelaxedTask(const GroundTask& t);

  /// Calls `reach(f)` for every relaxed fact true in packed state `s`: its true task facts,
  /// the complements of its false ones, and true_fact.
  template <typename Reach>
  void for_each_true(const std::uint64_t* s, int num_task_facts, Reach&& reach) const {
    for (int w = 0; w * 64 < num_task_facts; ++w)
      for (std::uint64_t bits = s[w]; bits; bits &= bits - 1) reach(w * 64 + std::countr_zero(bits));
    for (const auto& [f, not_f] : complements)
      if (((s[f / 64] >> (f % 64)) & 1U) == 0) reach(not_f);
    reach(true_fact);
  }
};

/// Shared Dijkstra-style exploration of the relaxation: fact costs under max or sum
/// aggregation, with per-op bookkeeping reused by LM-cut (precondition choice) and FF
/// (best supporters). Costs are small non-negative integers, so a bucket queue replaces the
/// binary heap; all buffers are reused across calls, so an evaluation does not allocate.
class RelaxedExploration {
 public:
  enum class Aggregation { Max, Sum };

  explicit RelaxedExploration(const RelaxedTask& rt);

  /// Runs the exploration from packed state `s` under the given op costs. With
  /// `stop_at_goal` it ends when the goal operator fires: the goal's cost is final then, and
  /// so are the costs and supporters of every fact a relaxed plan for it uses (h^max and h^FF
  /// need no more; LM-cut needs every fact's cost).
  void run(const std::uint64_t* s, int num_task_facts, const std::vector<int>& op_cost, Aggregation agg,
           bool stop_at_goal = false);

  [[nodiscard]] int cost(int f) const { return fact_cost_[static_cast<std::size_t>(f)]; }
  [[nodiscard]] int supporter(int f) const { return supporter_[static_cast<std::size_t>(f)]; }
  [[nodiscard]] bool op_reached(int o) const { return unsat_[static_cast<std::size_t>(o)] == 0; }
  /// Precondition of `o` with maximal h^max (valid after a Max run, for reached ops).
  [[nodiscard]] int pcf(int o) const { return op_pcf_[static_cast<std::size_t>(o)]; }

 private:
  template <bool kMax, bool kPcf, bool kSupport>
  void run_with_buckets(const std::uint64_t* s, int num_task_facts, const std::vector<int>& op_cost);
  // The same exploration with a binary heap; sums saturate below kInf.
  void run_with_heap(const std::uint64_t* s, int num_task_facts, const std::vector<int>& op_cost, Aggregation agg);

  const RelaxedTask& rt_;
  std::vector<int> fact_cost_;
  std::vector<int> supporter_;
  std::vector<int> unsat_;
  std::vector<int> pre_count_;
  std::vector<int> op_value_;
  std::vector<int> op_pcf_;
  std::vector<std::vector<int>> buckets_;
  std::vector<std::pair<int, int>> heap_;  ///< (cost, fact), a min-heap
  bool stop_at_goal_ = false;
};

/// What the delete-relaxation heuristics share: the relaxed task, its exploration and the
/// actions' own costs.
class RelaxationHeuristic : public Heuristic {
 protected:
  explicit RelaxationHeuristic(const GroundTask& t) : t_(t), rt_(t), ex_(rt_) {
    for (const auto& op : rt_.ops) base_cost_.push_back(op.cost);
  }

  const GroundTask& t_;
  RelaxedTask rt_;
  RelaxedExploration ex_;
  std::vector<int> base_cost_;
};

}  // namespace octamp::planning::detail
