#include "core/planning/relaxation.hpp"

#include <algorithm>
#include <functional>

namespace octamp::planning::detail {

namespace {

/// The largest action cost the bucket queue serves (see RelaxedExploration::run).
constexpr int kMaxBucketCost = 1000;

}  // namespace

RelaxedTask::RelaxedTask(const GroundTask& t) {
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

RelaxedExploration::RelaxedExploration(const RelaxedTask& rt)
    : rt_(rt), fact_cost_(static_cast<std::size_t>(rt.num_facts)), supporter_(fact_cost_.size()),
      unsat_(rt.ops.size()), op_value_(rt.ops.size()), op_pcf_(rt.ops.size()) {
  for (const auto& op : rt.ops) pre_count_.push_back(static_cast<int>(op.pre.size()));
}

void RelaxedExploration::run(const std::uint64_t* s, int num_task_facts, const std::vector<int>& op_cost,
                             Aggregation agg, bool stop_at_goal) {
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

template <bool kMax, bool kPcf, bool kSupport>
void RelaxedExploration::run_with_buckets(const std::uint64_t* s, int num_task_facts,
                                          const std::vector<int>& op_cost) {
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

void RelaxedExploration::run_with_heap(const std::uint64_t* s, int num_task_facts, const std::vector<int>& op_cost,
                                       Aggregation agg) {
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

}  // namespace octamp::planning::detail
