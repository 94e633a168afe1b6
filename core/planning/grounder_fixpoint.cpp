// Relaxed reachability over the grounder's rules: naive rounds, then semi-naive joins that
// find the same bindings in the same order.

#include <algorithm>
#include <queue>
#include <stdexcept>
#include <type_traits>

#include "core/planning/grounder_rules.hpp"

namespace octamp::planning::detail {

namespace {

/// How many enumeration steps of a naive round cost about as much as one entry of the joins'
/// setup: much less turns the small test domains (gripper, blocks world of 4) semi-naive where
/// naive rounds are cheaper, much more keeps a long reversed tower naive for most of its rounds
/// (docs/planner.md).
constexpr std::size_t kJoinCostPerEntry = 4;

/// What a step of a semi-naive join costs in naive enumeration steps: it also goes through
/// bind(), the priority queue and the timing of its binding. Measured about 1.5 on gripper of
/// 60 balls (callgrind); 2 leaves a margin for the wide tasks whose one costly round is
/// followed by one that finds nothing, and delays the towers' switch by a few cheap rounds.
constexpr double kJoinStepCost = 2.0;

}  // namespace

template <typename Reached, typename Emit>
void Grounder::enumerate(const Rule& r, std::size_t depth, std::vector<int>& b, const Reached& reached,
                         Emit&& emit) const {
  for (const auto& l : r.checks[depth])
    if (!holds(l, b, reached)) return;
  if (depth == b.size()) {
    emit(b);
    return;
  }
  round_steps_ += r.candidates[depth].size();
  for (int o : r.candidates[depth]) {
    b[depth] = o;
    enumerate(r, depth + 1, b, reached, emit);
  }
  b[depth] = -1;
}

template <typename Reached>
std::vector<AtomKey> Grounder::finish_fixpoint(const Reached& reached, BindingMap<char>& found, Order& order) const {
  std::vector<int> binding;
  for (std::size_t ri = 0; ri < rules_.size(); ++ri) {
    if (in_fixpoint(rules_[ri])) continue;
    binding.assign(rules_[ri].candidates.size(), -1);
    enumerate(rules_[ri], 0, binding, reached, [&](const std::vector<int>& b) {
      if (found.insert(ri, b, key_if_narrow(ri, b), rules_[ri].wide, 0)) order.emplace_back(ri, b);
    });
  }
  std::vector<AtomKey> keys;
  keys.reserve(reached.size());
  for (const auto& k : reached) {
    if constexpr (std::is_same_v<Reached, std::unordered_set<AtomKey>>) keys.push_back(k);
    else keys.push_back(k.first);
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

std::vector<AtomKey> Grounder::reach(Fixpoint mode, FixpointTrace& trace, BindingMap<char>& found, Order& order) {
  using Mode = Fixpoint::Mode;
  std::unordered_set<AtomKey> reached(4 * init_.size() + 64);
  for (AtomKey k : init_)
    if (fluent_[predicate_of(k)]) reached.insert(k);
  std::vector<std::pair<AtomKey, Stamp>> fresh;  // what the last round added
  fresh.reserve(reached.size() + 16);
  if (mode.mode == Mode::SwitchAfter && mode.switch_after == 0) {
    trace.semi_naive = true;
    return semi_naive(reached, fresh, true, found, order);
  }
  const std::size_t setup_steps = mode.mode == Mode::Auto ? kJoinCostPerEntry * join_setup_size() : 0;
  std::vector<int> binding;
  for (int round = 0;; ++round) {
    fresh.clear();
    round_steps_ = 0;
    for (std::size_t ri = 0; ri < rules_.size(); ++ri) {
      if (!in_fixpoint(rules_[ri])) continue;
      binding.assign(rules_[ri].candidates.size(), -1);
      enumerate(rules_[ri], 0, binding, reached, [&](const std::vector<int>& b) {
        if (!found.insert(ri, b, key_if_narrow(ri, b), rules_[ri].wide, 0)) return;
        const std::size_t by = order.size();
        order.emplace_back(ri, b);
        for (const auto& e : adds_of(rules_[ri])) {
          const AtomKey k = key_of(e, b);
          if (reached.insert(k).second) fresh.emplace_back(k, Stamp{round, static_cast<std::uint32_t>(ri), by});
        }
      });
    }
    ++trace.naive_rounds;
    if (fresh.empty()) return finish_fixpoint(reached, found, order);
    const bool turn = mode.mode == Mode::Auto
                          ? continuation_costs_less_than(round_steps_, setup_steps + reached.size(), fresh)
                          : mode.mode == Mode::SwitchAfter && round + 1 == mode.switch_after;
    if (turn) {
      trace.semi_naive = true;
      return semi_naive(reached, fresh, false, found, order);
    }
  }
}

bool Grounder::continuation_costs_less_than(std::size_t round_cost, std::size_t fixed_cost,
                                            const std::vector<std::pair<AtomKey, Stamp>>& fresh) {
  if (round_cost <= fixed_cost) return false;  // the paper's domains: no need for the estimate
  if (join_steps_.empty()) estimate_joins();
  const auto budget = static_cast<double>(round_cost);
  auto cost = static_cast<double>(fixed_cost);
  for (const auto& entry : fresh) {
    cost += kJoinStepCost * join_steps_[predicate_of(entry.first)];
    if (cost >= budget) return false;  // early: on a wide task `fresh` is most of the facts
  }
  return cost < budget;
}

void Grounder::estimate_joins() {
  join_steps_.assign(predicates_.size(), 0.0);
  for (const Rule& r : rules_) {
    if (!in_fixpoint(r)) continue;
    for (const auto& depth : r.checks)
      for (const auto& l : depth) {
        if (l.is_static) continue;
        double nodes = 1, steps = 0;
        for (std::size_t v = 0; v < r.candidates.size(); ++v) {
          if (std::find(l.args.begin(), l.args.end(), static_cast<Arg>(v)) != l.args.end()) continue;
          nodes *= static_cast<double>(r.candidates[v].size());
          steps += nodes;
        }
        join_steps_[static_cast<std::size_t>(l.predicate)] += steps;
      }
  }
}

std::size_t Grounder::join_setup_size() const {
  std::size_t size = 0;
  for (const Rule& r : rules_) {
    if (!in_fixpoint(r)) continue;
    std::size_t literals = 0, fluent = 0;
    for (const auto& depth : r.checks)
      for (const auto& l : depth) {
        ++literals;
        if (!l.is_static) ++fluent;
      }
    size += fluent * (1 + r.candidates.size() + literals);
  }
  return size;
}

std::vector<AtomKey> Grounder::semi_naive(const std::unordered_set<AtomKey>& start,
                                          const std::vector<std::pair<AtomKey, Stamp>>& fresh, bool from_scratch,
                                          BindingMap<char>& found, Order& order) {
  std::unordered_map<AtomKey, Stamp> reached(2 * start.size() + 64);
  for (AtomKey k : start) reached.emplace(k, Stamp{});
  for (const auto& [k, stamp] : fresh) reached[k] = stamp;
  plan_joins();

  std::vector<int> pool;  // the bindings of queued instances, back to back
  struct Pending {
    int round;
    std::uint32_t rule;
    AtomKey key;     ///< the binding as a number when it fits (its order is the bindings' order)
    std::size_t at;  ///< offset of the binding in `pool`
  };
  auto later = [&](const Pending& x, const Pending& y) {
    if (x.round != y.round) return x.round > y.round;
    if (x.rule != y.rule) return x.rule > y.rule;
    if (!rules_[x.rule].wide) return x.key > y.key;
    const auto n = static_cast<std::ptrdiff_t>(rules_[x.rule].candidates.size());
    const auto xb = pool.begin() + static_cast<std::ptrdiff_t>(x.at);
    const auto yb = pool.begin() + static_cast<std::ptrdiff_t>(y.at);
    return std::lexicographical_compare(yb, yb + n, xb, xb + n);
  };
  std::priority_queue<Pending, std::vector<Pending>, decltype(later)> queue(later);

  // The naive round that first finds binding b of rule ri: a check at depth k is evaluated
  // when the enumeration reaches the prefix b[0..k), so it sees a fact added in the same round
  // by an earlier rule, or by this rule's binding that comes before that prefix.
  auto round_of = [&](std::size_t ri, const std::vector<int>& b) {
    int round = 0;
    const Rule& r = rules_[ri];
    for (std::size_t k = 0; k < r.checks.size(); ++k)
      for (const auto& l : r.checks[k]) {
        if (l.is_static) continue;
        const auto it = reached.find(key_of(l, b));
        // push() is only called with bindings whose positive fluent checks hold
        if (it == reached.end())
          throw std::logic_error("grounder: a binding of rule " + std::to_string(ri) + " was timed before its fact " +
                                 name_of(key_of(l, b)) + " was reached");
        const Stamp& s = it->second;
        if (s.round < 0) continue;
        bool seen = s.rule < ri;
        if (s.rule == ri) {
          const auto& adder = order[s.by].second;
          const auto depth = static_cast<std::ptrdiff_t>(k);
          seen = std::lexicographical_compare(adder.begin(), adder.begin() + depth, b.begin(), b.begin() + depth);
        }
        round = std::max(round, seen ? s.round : s.round + 1);
      }
    return round;
  };
  auto push = [&](std::size_t ri, const std::vector<int>& b, bool initially) {
    const AtomKey key = key_if_narrow(ri, b);
    if (!found.insert(ri, b, key, rules_[ri].wide, 0)) return;
    const std::size_t at = pool.size();
    pool.insert(pool.end(), b.begin(), b.end());
    queue.push(Pending{initially ? 0 : round_of(ri, b), static_cast<std::uint32_t>(ri), key, at});
  };

  std::vector<int> b, args;
  // every rule instance that needs f and whose other facts are all reached
  auto join_fact = [&](AtomKey f) {
    const std::size_t pi = predicate_of(f);
    args.resize(predicates_[pi].params.size());
    AtomKey rest = f / predicates_.size();
    for (std::size_t i = args.size(); i-- > 0;) {
      args[i] = static_cast<int>(rest % num_objects_);
      rest /= num_objects_;
    }
    for (const JoinPlan& plan : joins_[pi]) {
      if (!bind(plan, args, b)) continue;
      join(plan, plan.bound, b, reached, [&](const std::vector<int>& nb) { push(plan.rule, nb, false); });
    }
  };
  if (from_scratch) {
    for (std::size_t ri = 0; ri < rules_.size(); ++ri) {
      if (!in_fixpoint(rules_[ri])) continue;
      b.assign(rules_[ri].candidates.size(), -1);
      enumerate(rules_[ri], 0, b, reached, [&](const std::vector<int>& nb) { push(ri, nb, true); });
    }
  }
  for (const auto& entry : fresh) join_fact(entry.first);
  while (!queue.empty()) {
    const Pending next = queue.top();
    queue.pop();
    const Rule& r = rules_[next.rule];
    const auto from = pool.begin() + static_cast<std::ptrdiff_t>(next.at);
    const std::size_t by = order.size();
    order.emplace_back(next.rule, std::vector<int>(from, from + static_cast<std::ptrdiff_t>(r.candidates.size())));
    for (const auto& e : adds_of(r)) {
      const AtomKey f = key_of(e, order[by].second);
      if (reached.try_emplace(f, Stamp{next.round, next.rule, by}).second) join_fact(f);
    }
  }
  return finish_fixpoint(reached, found, order);
}

void Grounder::plan_joins() {
  joins_.assign(predicates_.size(), {});
  for (std::size_t ri = 0; ri < rules_.size(); ++ri) {
    const Rule& r = rules_[ri];
    if (!in_fixpoint(r)) continue;
    for (const auto& depth : r.checks)
      for (const auto& l : depth) {
        if (l.is_static) continue;
        JoinPlan plan;
        plan.rule = ri;
        plan.literal = &l;
        std::vector<char> taken(r.candidates.size(), 0);
        for (Arg a : l.args)
          if (a >= 0 && !taken[static_cast<std::size_t>(a)]) {
            taken[static_cast<std::size_t>(a)] = 1;
            plan.order.push_back(a);
          }
        plan.bound = plan.order.size();
        for (std::size_t v = 0; v < r.candidates.size(); ++v)
          if (!taken[v]) plan.order.push_back(static_cast<int>(v));
        std::vector<std::size_t> position(r.candidates.size());
        for (std::size_t k = 0; k < plan.order.size(); ++k) position[static_cast<std::size_t>(plan.order[k])] = k;
        plan.checks.resize(plan.order.size() + 1);
        for (const auto& other_depth : r.checks)
          for (const auto& c : other_depth) {
            if (&c == &l) continue;  // the fact itself
            std::size_t last = 0;
            for (Arg a : c.args)
              if (a >= 0) last = std::max(last, position[static_cast<std::size_t>(a)] + 1);
            plan.checks[std::max(last, plan.bound)].push_back(&c);
          }
        joins_[static_cast<std::size_t>(l.predicate)].push_back(std::move(plan));
      }
  }
}

bool Grounder::bind(const JoinPlan& plan, const std::vector<int>& args, std::vector<int>& b) const {
  const Rule& r = rules_[plan.rule];
  const CompiledLiteral& l = *plan.literal;
  for (std::size_t i = 0; i < l.args.size(); ++i) {
    const Arg a = l.args[i];
    if (a < 0 ? -1 - a != args[i]
              : !std::binary_search(r.candidates[static_cast<std::size_t>(a)].begin(),
                                    r.candidates[static_cast<std::size_t>(a)].end(), args[i]))
      return false;
  }
  b.assign(r.candidates.size(), -1);
  for (std::size_t i = 0; i < l.args.size(); ++i) {
    if (l.args[i] < 0) continue;
    int& v = b[static_cast<std::size_t>(l.args[i])];
    if (v >= 0 && v != args[i]) return false;
    v = args[i];
  }
  return true;
}

template <typename Reached, typename Emit>
void Grounder::join(const JoinPlan& plan, std::size_t k, std::vector<int>& b, const Reached& reached,
                    Emit&& emit) const {
  for (const CompiledLiteral* l : plan.checks[k])
    if (!holds(*l, b, reached)) return;
  if (k == plan.order.size()) {
    emit(b);
    return;
  }
  const auto v = static_cast<std::size_t>(plan.order[k]);
  for (int o : rules_[plan.rule].candidates[v]) {
    b[v] = o;
    join(plan, k + 1, b, reached, emit);
  }
  b[v] = -1;
}

}  // namespace octamp::planning::detail
