#include "core/planning/heuristics.hpp"

#include <algorithm>
#include <bit>
#include <stdexcept>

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

constexpr int kInf = Heuristic::kInfinity;
constexpr int kMaxBucketCost = 1000;

/// The delete relaxation as operator lists, with two artificial facts: `true_fact`
/// (precondition of operators that have none) and `goal_fact` (added by an artificial
/// zero-cost goal operator whose preconditions are the goal atoms). An action with
/// conditional effects gives one operator for its unconditional adds and one per conditional
/// effect (precondition and condition together); they share the action as their `owner`, so
/// that LM-cut charges a landmark once per action (Röger, Pommerening & Helmert 2014).
///
/// A basic fact that some condition or the goal wants false gets a complement fact "not f",
/// true in a state where f is false and added by every operator that deletes f (and does not
/// add it back): the relaxation of the task in which both are kept, as Fast Downward's
/// translation to finite-domain variables keeps them. Dropping negative conditions instead
/// relaxes further and can say nothing: a goal of only negative literals (quantum-layout:
/// ten "(not (rcnot g))") had h = 0 in every state, where the complements give LM-cut 10,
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

  explicit RelaxedTask(const GroundTask& t) {
    true_fact = t.num_facts();
    goal_fact = t.num_facts() + 1;
    num_facts = t.num_facts() + 2;
    std::vector<int> complement(static_cast<std::size_t>(t.num_facts()), -1);
    {
      std::vector<char> derived(static_cast<std::size_t>(t.num_facts()), 0);
      for (int f : t.derived) derived[static_cast<std::size_t>(f)] = 1;
      std::vector<char> wanted_false(static_cast<std::size_t>(t.num_facts()), 0);
      auto want = [&](const std::vector<int>& facts) {
        for (int f : facts)
          if (!derived[static_cast<std::size_t>(f)]) wanted_false[static_cast<std::size_t>(f)] = 1;
      };
      for (const auto& a : t.actions) {
        want(a.pre_neg);
        for (const auto& e : a.conditional) want(e.pre_neg);
      }
      for (const auto& x : t.axioms) want(x.pre_neg);
      want(t.goal_neg);
      for (int f = 0; f < t.num_facts(); ++f)
        if (wanted_false[static_cast<std::size_t>(f)]) {
          complement[static_cast<std::size_t>(f)] = num_facts;
          complements.emplace_back(f, num_facts++);
        }
    }
    // positive facts plus the complements of the negative ones
    auto conditions = [&](std::vector<int> pos, const std::vector<int>& neg) {
      for (int f : neg)
        if (complement[static_cast<std::size_t>(f)] >= 0) pos.push_back(complement[static_cast<std::size_t>(f)]);
      return pos;
    };
    // adds plus the complements of the deletes not added back by `adds_too`
    auto effects = [&](std::vector<int> add, const std::vector<int>& del, const std::vector<int>& adds_too) {
      for (int f : del)
        if (complement[static_cast<std::size_t>(f)] >= 0 &&
            std::find(adds_too.begin(), adds_too.end(), f) == adds_too.end() &&
            std::find(add.begin(), add.end(), f) == add.end())
          add.push_back(complement[static_cast<std::size_t>(f)]);
      return add;
    };
    auto add_op = [&](std::vector<int> pre, std::vector<int> add, int cost, int owner) {
      if (pre.empty()) pre.push_back(true_fact);
      std::sort(pre.begin(), pre.end());
      pre.erase(std::unique(pre.begin(), pre.end()), pre.end());
      max_cost = std::max(max_cost, cost);
      ops.push_back({std::move(pre), std::move(add), cost, owner});
    };
    for (int i = 0; i < t.num_actions(); ++i) {
      const auto& a = t.actions[static_cast<std::size_t>(i)];
      const std::vector<int> pre = conditions(a.pre, a.pre_neg);
      // an action with only conditional adds still gets its own op: it keeps owners dense
      add_op(pre, effects(a.add, a.del, {}), a.cost, i);
      for (const auto& e : a.conditional) {
        std::vector<int> add = effects(e.add, e.del, a.add);
        if (add.empty()) continue;
        std::vector<int> both = conditions(pre, e.pre_neg);
        both.insert(both.end(), e.pre.begin(), e.pre.end());
        add_op(std::move(both), std::move(add), a.cost, i);
        one_op_per_owner = false;
      }
    }
    goal_op = static_cast<int>(ops.size());
    add_op(conditions(t.goal_pos, t.goal_neg), {goal_fact}, 0, t.num_actions());
    // axioms are free rules of the relaxation
    for (std::size_t i = 0; i < t.axioms.size(); ++i)
      add_op(conditions(t.axioms[i].pre, t.axioms[i].pre_neg), {t.axioms[i].head}, 0,
             t.num_actions() + 1 + static_cast<int>(i));
    pre_of.resize(static_cast<std::size_t>(num_facts));
    achievers.resize(static_cast<std::size_t>(num_facts));
    ops_of_owner.resize(static_cast<std::size_t>(t.num_actions()) + 1 + t.axioms.size());
    for (int i = 0; i < static_cast<int>(ops.size()); ++i) {
      const Op& op = ops[static_cast<std::size_t>(i)];
      for (int f : op.pre) pre_of[static_cast<std::size_t>(f)].push_back(i);
      for (int f : op.add) achievers[static_cast<std::size_t>(f)].push_back(i);
      ops_of_owner[static_cast<std::size_t>(op.owner)].push_back(i);
    }
  }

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

  explicit RelaxedExploration(const RelaxedTask& rt)
      : rt_(rt), fact_cost_(static_cast<std::size_t>(rt.num_facts)), supporter_(fact_cost_.size()),
        unsat_(rt.ops.size()), op_value_(rt.ops.size()), op_pcf_(rt.ops.size()) {
    for (const auto& op : rt.ops) pre_count_.push_back(static_cast<int>(op.pre.size()));
  }

  /// Runs the exploration from packed state `s` under the given op costs. With
  /// `stop_at_goal` it ends when the goal operator fires: the goal's cost is final then, and
  /// so are the costs and supporters of every fact a relaxed plan for it uses (h^max and h^FF
  /// need no more; LM-cut needs every fact's cost).
  void run(const std::uint64_t* s, int num_task_facts, const std::vector<int>& op_cost, Aggregation agg,
           bool stop_at_goal = false) {
    stop_at_goal_ = stop_at_goal;
    const bool max = agg == Aggregation::Max;
    // What each caller reads: LM-cut the precondition choice (pcf), h^FF the supporters; h^max
    // only the costs. Buffers nobody reads are neither cleared nor written.
    const bool pcf = max && !stop_at_goal;
    const bool support = !max;
    std::fill(fact_cost_.begin(), fact_cost_.end(), kInf);
    if (support) std::fill(supporter_.begin(), supporter_.end(), -1);
    std::copy(pre_count_.begin(), pre_count_.end(), unsat_.begin());
    if (!max) std::fill(op_value_.begin(), op_value_.end(), 0);
    if (pcf) std::fill(op_pcf_.begin(), op_pcf_.end(), -1);
    // Small costs (unit-cost tasks, most cost tasks) use a bucket queue; a task whose actions
    // cost more than kMaxBucketCost would need as many buckets as its largest h value, so it
    // uses a binary heap instead.
    if (rt_.max_cost <= kMaxBucketCost) {
      if (max && pcf) run_with_buckets<true, true, false>(s, num_task_facts, op_cost);
      else if (max) run_with_buckets<true, false, false>(s, num_task_facts, op_cost);
      else run_with_buckets<false, false, true>(s, num_task_facts, op_cost);
    } else {
      // the heap path keeps every buffer: clear the ones skipped above
      if (!support) std::fill(supporter_.begin(), supporter_.end(), -1);
      if (max) std::fill(op_value_.begin(), op_value_.end(), 0);
      if (!pcf) std::fill(op_pcf_.begin(), op_pcf_.end(), -1);
      run_with_heap(s, num_task_facts, op_cost, agg);
    }
  }

  [[nodiscard]] int cost(int f) const { return fact_cost_[static_cast<std::size_t>(f)]; }
  [[nodiscard]] int supporter(int f) const { return supporter_[static_cast<std::size_t>(f)]; }
  [[nodiscard]] bool op_reached(int o) const { return unsat_[static_cast<std::size_t>(o)] == 0; }
  /// Precondition of `o` with maximal h^max (valid after a Max run, for reached ops).
  [[nodiscard]] int pcf(int o) const { return op_pcf_[static_cast<std::size_t>(o)]; }

 private:
  template <bool kMax, bool kPcf, bool kSupport>
  void run_with_buckets(const std::uint64_t* s, int num_task_facts, const std::vector<int>& op_cost) {
    for (auto& b : buckets_) b.clear();
    auto reach = [&](int f, int c, int by) {
      if (c < fact_cost_[static_cast<std::size_t>(f)]) {
        fact_cost_[static_cast<std::size_t>(f)] = c;
        if constexpr (kSupport) supporter_[static_cast<std::size_t>(f)] = by;
        if (static_cast<std::size_t>(c) >= buckets_.size()) buckets_.resize(static_cast<std::size_t>(c) + 1);
        buckets_[static_cast<std::size_t>(c)].push_back(f);
      }
    };
    rt_.for_each_true(s, num_task_facts, [&](int f) { reach(f, 0, -1); });
    for (std::size_t c = 0; c < buckets_.size(); ++c) {
      // buckets_ may grow while bucket c is processed; index, do not iterate
      for (std::size_t k = 0; k < buckets_[c].size(); ++k) {
        const int f = buckets_[c][k];
        if (static_cast<int>(c) > fact_cost_[static_cast<std::size_t>(f)]) continue;
        const int cost = static_cast<int>(c);
        for (int o : rt_.pre_of[static_cast<std::size_t>(f)]) {
          if constexpr (kPcf) op_pcf_[static_cast<std::size_t>(o)] = f;  // the last precondition reached is the max
          if constexpr (!kMax) op_value_[static_cast<std::size_t>(o)] += cost;
          if (--unsat_[static_cast<std::size_t>(o)] == 0) {
            // max: facts arrive in cost order, so the last precondition's cost is the max
            const int total = (kMax ? cost : op_value_[static_cast<std::size_t>(o)]) + op_cost[static_cast<std::size_t>(o)];
            for (int e : rt_.ops[static_cast<std::size_t>(o)].add) reach(e, total, o);
            if (o == rt_.goal_op && stop_at_goal_) return;
          }
        }
      }
    }
  }

  // The same exploration with a binary heap; sums saturate below kInf.
  void run_with_heap(const std::uint64_t* s, int num_task_facts, const std::vector<int>& op_cost, Aggregation agg) {
    heap_.clear();
    auto reach = [&](int f, int c, int by) {
      if (c < fact_cost_[static_cast<std::size_t>(f)]) {
        fact_cost_[static_cast<std::size_t>(f)] = c;
        supporter_[static_cast<std::size_t>(f)] = by;
        heap_.emplace_back(c, f);
        std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
      }
    };
    rt_.for_each_true(s, num_task_facts, [&](int f) { reach(f, 0, -1); });
    while (!heap_.empty()) {
      std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
      const auto [cost, f] = heap_.back();
      heap_.pop_back();
      if (cost > fact_cost_[static_cast<std::size_t>(f)]) continue;
      for (int o : rt_.pre_of[static_cast<std::size_t>(f)]) {
        auto& v = op_value_[static_cast<std::size_t>(o)];
        if (agg == Aggregation::Max) {
          v = cost;
          op_pcf_[static_cast<std::size_t>(o)] = f;
        } else {
          v = static_cast<int>(std::min<long long>(static_cast<long long>(v) + cost, kInf - 1));
        }
        if (--unsat_[static_cast<std::size_t>(o)] == 0) {
          const int total = static_cast<int>(
              std::min<long long>(static_cast<long long>(v) + op_cost[static_cast<std::size_t>(o)], kInf - 1));
          for (int e : rt_.ops[static_cast<std::size_t>(o)].add) reach(e, total, o);
          if (o == rt_.goal_op && stop_at_goal_) return;
        }
      }
    }
  }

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

class HMaxHeuristic final : public RelaxationHeuristic {
 public:
  explicit HMaxHeuristic(const GroundTask& t) : RelaxationHeuristic(t) {}
  int compute(const std::uint64_t* s) override {
    ex_.run(s, t_.num_facts(), base_cost_, RelaxedExploration::Aggregation::Max, /*stop_at_goal=*/true);
    return ex_.cost(rt_.goal_fact);
  }
  [[nodiscard]] bool admissible() const override { return true; }
};

/// LM-cut with incremental h^max: after each cut only costs decrease, so h^max values are
/// lowered by propagating from the cut's effects instead of being recomputed from scratch
/// (the same idea as Fast Downward's implementation, written for octamp's relaxed task).
class LmCutHeuristic final : public RelaxationHeuristic {
 public:
  explicit LmCutHeuristic(const GroundTask& t)
      : RelaxationHeuristic(t), h_(static_cast<std::size_t>(rt_.num_facts)), maxpre_(rt_.ops.size()),
        pcf_(rt_.ops.size()), in_zone_(static_cast<std::size_t>(rt_.num_facts)),
        in_v0_(static_cast<std::size_t>(rt_.num_facts)), in_cut_(rt_.ops.size()),
        owner_seen_(rt_.ops_of_owner.size(), 0) {}

  int compute(const std::uint64_t* s) override {
    cost_ = base_cost_;
    ex_.run(s, t_.num_facts(), cost_, RelaxedExploration::Aggregation::Max);
    const int hmax = ex_.cost(rt_.goal_fact);
    if (hmax == kInf) return kInf;
    for (int f = 0; f < rt_.num_facts; ++f) h_[static_cast<std::size_t>(f)] = ex_.cost(f);
    for (int o = 0; o < static_cast<int>(rt_.ops.size()); ++o) {
      reached_op(o) = ex_.op_reached(o);
      if (reached_op(o)) {
        pcf_[static_cast<std::size_t>(o)] = ex_.pcf(o);
        maxpre_[static_cast<std::size_t>(o)] = h_[static_cast<std::size_t>(ex_.pcf(o))];
      }
    }
    int h = 0;
    while (h_[static_cast<std::size_t>(rt_.goal_fact)] != 0) {
      mark_goal_zone();
      const int m = find_cut(s);
      if (m <= 0 || cut_.empty()) break;  // cannot happen for a consistent justification graph
      h += m;
      // The landmark is a set of actions: an action whose several operators (conditional
      // effects) are in the cut pays once, and all its operators get the lowered cost.
      lowered_.clear();
      if (rt_.one_op_per_owner) {
        for (int o : cut_) cost_[static_cast<std::size_t>(o)] -= m;
        lower_hmax(cut_);
        continue;
      }
      for (int o : cut_) {
        const int owner = rt_.ops[static_cast<std::size_t>(o)].owner;
        if (owner_seen_[static_cast<std::size_t>(owner)]) continue;
        owner_seen_[static_cast<std::size_t>(owner)] = 1;
        for (int x : rt_.ops_of_owner[static_cast<std::size_t>(owner)]) {
          cost_[static_cast<std::size_t>(x)] -= m;
          if (reached_[static_cast<std::size_t>(x)]) lowered_.push_back(x);
        }
      }
      for (int o : cut_) owner_seen_[static_cast<std::size_t>(rt_.ops[static_cast<std::size_t>(o)].owner)] = 0;
      lower_hmax(lowered_);
    }
    // Charging per action lowers the cost of operators outside the cut too, so with
    // conditional effects the sum can fall below h^max; both are admissible, so take the
    // larger (for tasks without conditional effects the sum is never below h^max).
    return std::max(h, hmax);
  }
  [[nodiscard]] bool admissible() const override { return true; }

 private:
  std::vector<char>::reference reached_op(int o) {
    if (reached_.size() != rt_.ops.size()) reached_.assign(rt_.ops.size(), 0);
    return reached_[static_cast<std::size_t>(o)];
  }

  // Facts from which the goal is reached over zero-cost justification-graph edges.
  void mark_goal_zone() {
    std::fill(in_zone_.begin(), in_zone_.end(), false);
    stack_.assign(1, rt_.goal_fact);
    in_zone_[static_cast<std::size_t>(rt_.goal_fact)] = true;
    while (!stack_.empty()) {
      const int f = stack_.back();
      stack_.pop_back();
      for (int o : rt_.achievers[static_cast<std::size_t>(f)]) {
        if (!reached_[static_cast<std::size_t>(o)] || cost_[static_cast<std::size_t>(o)] != 0) continue;
        const int p = pcf_[static_cast<std::size_t>(o)];
        if (!in_zone_[static_cast<std::size_t>(p)]) {
          in_zone_[static_cast<std::size_t>(p)] = true;
          stack_.push_back(p);
        }
      }
    }
  }

  // Forward from the state over justification edges without entering the goal zone;
  // the ops that cross into it form the cut. Returns the cut's minimum cost.
  int find_cut(const std::uint64_t* s) {
    std::fill(in_v0_.begin(), in_v0_.end(), false);
    for (int o : cut_) in_cut_[static_cast<std::size_t>(o)] = false;
    cut_.clear();
    stack_.clear();
    auto visit = [&](int f) {
      if (!in_v0_[static_cast<std::size_t>(f)] && !in_zone_[static_cast<std::size_t>(f)]) {
        in_v0_[static_cast<std::size_t>(f)] = true;
        stack_.push_back(f);
      }
    };
    rt_.for_each_true(s, t_.num_facts(), visit);
    int m = kInf;
    while (!stack_.empty()) {
      const int f = stack_.back();
      stack_.pop_back();
      for (int o : rt_.pre_of[static_cast<std::size_t>(f)]) {
        if (!reached_[static_cast<std::size_t>(o)] || pcf_[static_cast<std::size_t>(o)] != f) continue;
        bool crosses = false;  // m is the same for all operators of an owner: they share its cost
        for (int e : rt_.ops[static_cast<std::size_t>(o)].add) {
          if (in_zone_[static_cast<std::size_t>(e)]) crosses = true;
          else visit(e);
        }
        if (crosses && !in_cut_[static_cast<std::size_t>(o)]) {
          in_cut_[static_cast<std::size_t>(o)] = true;
          cut_.push_back(o);
          m = std::min(m, cost_[static_cast<std::size_t>(o)]);
        }
      }
    }
    return m == kInf ? 0 : m;
  }

  // Costs only went down, so h^max only goes down: propagate decreases from the cut.
  void lower_hmax(const std::vector<int>& cheaper) {
    stack_.clear();
    auto offer = [&](int o) {
      const int v = maxpre_[static_cast<std::size_t>(o)] + cost_[static_cast<std::size_t>(o)];
      for (int e : rt_.ops[static_cast<std::size_t>(o)].add) {
        if (v < h_[static_cast<std::size_t>(e)]) {
          h_[static_cast<std::size_t>(e)] = v;
          stack_.push_back(e);
        }
      }
    };
    for (int o : cheaper) offer(o);
    while (!stack_.empty()) {
      const int f = stack_.back();
      stack_.pop_back();
      for (int o : rt_.pre_of[static_cast<std::size_t>(f)]) {
        if (!reached_[static_cast<std::size_t>(o)]) continue;
        // Only lowering an op's maximal precondition can lower its max: h(pcf(o)) == maxpre(o)
        // holds for every reached op (a lowered pcf is on the stack and recomputes o when popped),
        // and lowering any other precondition leaves the max where it is. (The old test also
        // required h(f) >= maxpre(o), which never holds for a strictly lowered non-pcf f, so
        // every op of every lowered fact was rescanned for nothing.)
        if (pcf_[static_cast<std::size_t>(o)] != f) continue;
        int best = -1, value = -1;
        for (int p : rt_.ops[static_cast<std::size_t>(o)].pre) {
          if (h_[static_cast<std::size_t>(p)] > value) {
            value = h_[static_cast<std::size_t>(p)];
            best = p;
          }
        }
        if (value == maxpre_[static_cast<std::size_t>(o)] && best != pcf_[static_cast<std::size_t>(o)] &&
            h_[static_cast<std::size_t>(pcf_[static_cast<std::size_t>(o)])] == value)
          best = pcf_[static_cast<std::size_t>(o)];  // keep the old choice on ties: fewer changes
        pcf_[static_cast<std::size_t>(o)] = best;
        if (value < maxpre_[static_cast<std::size_t>(o)]) {
          maxpre_[static_cast<std::size_t>(o)] = value;
          offer(o);
        }
      }
    }
  }

  std::vector<int> cost_;  // base costs lowered by the cuts so far
  std::vector<int> h_;
  std::vector<int> maxpre_;
  std::vector<int> pcf_;
  std::vector<char> reached_;
  std::vector<char> in_zone_;
  std::vector<char> in_v0_;
  std::vector<char> in_cut_;
  std::vector<int> stack_;
  std::vector<int> cut_;
  std::vector<int> lowered_;       // reached operators whose cost the last cut lowered
  std::vector<char> owner_seen_;   // per action, while a cut is charged
};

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

std::unique_ptr<Heuristic> make_heuristic(HeuristicKind kind, const GroundTask& task) {
  switch (kind) {
    case HeuristicKind::Blind: return std::make_unique<BlindHeuristic>(task);
    case HeuristicKind::HMax: return std::make_unique<HMaxHeuristic>(task);
    case HeuristicKind::LmCut: return std::make_unique<LmCutHeuristic>(task);
    case HeuristicKind::FF: return std::make_unique<FFHeuristic>(task);
    case HeuristicKind::Auto: return make_heuristic(resolve_heuristic(kind, task), task);
  }
  throw std::invalid_argument("unknown heuristic kind");
}

}  // namespace octamp::planning
