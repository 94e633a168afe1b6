#include "core/planning/grounder.hpp"

#include <algorithm>
#include <map>
#include <queue>
#include <set>
#include <stdexcept>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>

#include "core/pddl/pddl_error.hpp"
#include "core/planning/grounder_testing.hpp"
#include "core/planning/normalizer.hpp"

namespace octamp::planning {

namespace {

using AtomKey = std::uint64_t;

/// A lifted argument: a variable index (>= 0) or a fixed object (encoded as -1 - object).
using Arg = int;

/// A precompiled literal over a rule's variables.
struct CompiledLiteral {
  int predicate = -1;  ///< -1 for equality
  std::vector<Arg> args;
  bool negated = false;
  bool is_static = false;
};

/// What relaxed reachability enumerates: an action (its parameters), or one of its
/// non-simple effects (the action's parameters followed by the effect's variables).
struct Rule {
  std::size_t action = 0;
  int effect = -1;                                   ///< -1: the action itself
  int axiom = -1;                                    ///< >= 0: a rule of a derived predicate (not an action)
  std::vector<std::vector<int>> candidates;          ///< objects allowed per variable (by type)
  std::vector<std::vector<CompiledLiteral>> checks;  ///< literals fully bound once variable k-1 is (index 0: none)
  std::vector<CompiledLiteral> adds;                 ///< an effect rule's atom when it adds (an action's are its simple adds)
  bool wide = false;  ///< its bindings do not fit one 64-bit key: they are kept as vectors
};

/// Hash of a binding kept as a vector (FNV-1a over its numbers).
struct BindingHash {
  std::size_t operator()(const std::vector<int>& v) const noexcept {
    std::uint64_t h = 1469598103934665603ULL;
    for (int x : v) {
      h ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(x));
      h *= 1099511628211ULL;
    }
    return static_cast<std::size_t>(h);
  }
};

/// Bindings of rules seen so far, or the ground action of an action rule's binding: a 64-bit
/// key for most rules, a vector for the few with too many variables to pack.
template <typename Value>
class BindingMap {
 public:
  explicit BindingMap(std::size_t expected = 0) { narrow_.reserve(expected); }
  /// Inserts (ri, b) -> v; false when the binding was there.
  bool insert(std::size_t ri, const std::vector<int>& b, std::uint64_t key, bool wide, Value v) {
    // try_emplace: most bindings a naive round meets are there already, and emplace would
    // allocate a node for each before finding that
    if (!wide) return narrow_.try_emplace(key, v).second;
    std::vector<int> k = b;
    k.push_back(static_cast<int>(ri));
    return wide_.try_emplace(std::move(k), v).second;
  }
  [[nodiscard]] const Value* find(std::size_t ri, const std::vector<int>& b, std::uint64_t key, bool wide) const {
    if (!wide) {
      const auto it = narrow_.find(key);
      return it == narrow_.end() ? nullptr : &it->second;
    }
    std::vector<int> k = b;
    k.push_back(static_cast<int>(ri));
    const auto it = wide_.find(k);
    return it == wide_.end() ? nullptr : &it->second;
  }
  [[nodiscard]] bool empty() const { return narrow_.empty() && wide_.empty(); }

 private:
  std::unordered_map<std::uint64_t, Value> narrow_;
  std::unordered_map<std::vector<int>, Value, BindingHash> wide_;
};

/// A non-simple effect of an action: quantified, conditional or both.
struct CompiledEffect {
  std::vector<CompiledLiteral> fluent_condition;
  CompiledLiteral literal;
};

struct CompiledAction {
  const NormalAction* normal = nullptr;
  std::size_t rule = 0;
  std::vector<CompiledLiteral> fluent_pre;  ///< for building the ground action
  std::vector<CompiledLiteral> add;         ///< simple effects
  std::vector<CompiledLiteral> del;
  std::vector<CompiledEffect> effects;
};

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

/// The fact that a compiled disjunctive goal adds; not an atom any domain can name.
const char* const kGoalFact = "<goal reached>";

class Grounder {
 public:
  Grounder(const pddl::Domain& d, const pddl::Problem& p) : d_(d), p_(p), normal_(normalize(d, p)) {
    for (std::size_t i = 0; i < p.objects.size(); ++i) object_index_[p.objects[i].name] = static_cast<int>(i);
    // the domain's predicates, then those the normaliser introduced for universal conditions
    predicates_ = d.predicates;
    predicates_.insert(predicates_.end(), normal_.new_predicates.begin(), normal_.new_predicates.end());
    for (std::size_t i = 0; i < predicates_.size(); ++i) predicate_index_[predicates_[i].name] = static_cast<int>(i);
    num_objects_ = std::max<std::uint64_t>(1, p.objects.size());
    fluent_.assign(predicates_.size(), false);
    for (const auto& a : d.actions)
      for (const auto& e : a.effects) fluent_[static_cast<std::size_t>(predicate_index_.at(e.literal.atom.predicate))] = true;
    for (const auto& ax : normal_.axioms) fluent_[static_cast<std::size_t>(predicate_index_.at(ax.head.predicate))] = true;
    // The key packs predicate and arguments in base num_objects; make sure it fits 64 bits.
    for (const auto& pr : predicates_) {
      long double range = static_cast<long double>(std::max<std::size_t>(1, predicates_.size()));
      for (std::size_t k = 0; k < pr.params.size(); ++k) range *= static_cast<long double>(num_objects_);
      if (range > 1.8e19L)
        throw std::invalid_argument("predicate '" + pr.name + "' has too many arguments to ground over " +
                                    std::to_string(p.objects.size()) + " objects");
    }
    for (const auto& a : p.init) init_.insert(key_of_ground(a));
  }

  GroundTask run(detail::Fixpoint mode, detail::FixpointTrace& trace) {
    compile();
    compile_axioms();
    for (auto& r : rules_) {
      long double range = static_cast<long double>(std::max<std::size_t>(1, rules_.size()));
      for (std::size_t k = 0; k < r.candidates.size(); ++k) range *= static_cast<long double>(num_objects_);
      r.wide = range > 1.8e19L;
    }
    BindingMap<char> found(256);
    Order order;  // (rule, binding) in the order the naive fixpoint first finds them
    // the reachable fluent atoms, sorted: dense fact indices in key order, for determinism
    const std::vector<AtomKey> keys = reach(mode, trace, found, order);
    GroundTask task;
    for (AtomKey k : keys) {
      index_[k] = static_cast<int>(task.facts.size());
      task.facts.push_back(name_of(k));
    }
    for (AtomKey k : init_) {
      const int f = lookup(k);
      if (f >= 0) task.init.push_back(f);
    }
    std::sort(task.init.begin(), task.init.end());

    const bool unit_cost = !p_.minimize_total_cost;
    BindingMap<int> action_of_binding;  // action rule binding -> ground action index
    task.actions.reserve(order.size());
    for (const auto& [ri, b] : order) {
      const Rule& rule = rules_[ri];
      if (rule.axiom >= 0) ground_axiom(rule, b, task);
      if (rule.effect >= 0 || rule.axiom >= 0) continue;
      const CompiledAction& ca = actions_[rule.action];
      GroundAction g;
      g.name = ca.normal->schema->name;
      for (std::size_t k = 0; k < ca.normal->schema->params.size(); ++k)
        g.args.push_back(p_.objects[static_cast<std::size_t>(b[k])].name);
      for (const auto& l : ca.fluent_pre) {
        const int f = lookup(key_of(l, b));
        if (!l.negated) {
          g.pre.push_back(f);  // reachable by construction
        } else if (f >= 0) {
          g.pre_neg.push_back(f);  // an unreachable atom is always false: the literal holds
        }
      }
      for (const auto& e : ca.add) g.add.push_back(lookup(key_of(e, b)));
      for (const auto& e : ca.del) {
        const int f = lookup(key_of(e, b));
        if (f >= 0) g.del.push_back(f);
      }
      normalise(g.pre);
      normalise(g.pre_neg);
      // contradictory preconditions can never hold
      std::vector<int> both;
      std::set_intersection(g.pre.begin(), g.pre.end(), g.pre_neg.begin(), g.pre_neg.end(), std::back_inserter(both));
      if (!both.empty()) continue;
      g.cost = unit_cost ? 1 : cost_of(*ca.normal, g);
      if (!ca.effects.empty())
        action_of_binding.insert(ri, b, key_if_narrow(ri, b), rule.wide, static_cast<int>(task.actions.size()));
      task.actions.push_back(std::move(g));
    }
    if (!action_of_binding.empty()) attach_effects(order, action_of_binding, task);
    std::stable_sort(task.axioms.begin(), task.axioms.end(),
                     [](const GroundAxiom& a, const GroundAxiom& b) { return a.stratum < b.stratum; });
    for (const auto& ax : task.axioms) task.derived.push_back(ax.head);
    normalise(task.derived);
    for (auto& g : task.actions) finish_effects(g);
    ground_goal(task);
    return task;
  }

 private:
  using Order = std::vector<std::pair<std::size_t, std::vector<int>>>;

  /// Rules that can add a fact take part in the fixpoint; delete-only effects cannot.
  static bool in_fixpoint(const Rule& r) { return r.effect < 0 || !r.adds.empty(); }

  [[nodiscard]] const std::vector<CompiledLiteral>& adds_of(const Rule& r) const {
    return r.effect < 0 && r.axiom < 0 ? actions_[r.action].add : r.adds;
  }

  /// Delete-only effects add nothing, so they are enumerated once, against the fixpoint;
  /// returns the reached atoms, sorted.
  template <typename Reached>
  std::vector<AtomKey> finish_fixpoint(const Reached& reached, BindingMap<char>& found, Order& order) const {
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

  /// When the naive rounds first have a fact: in round `round` (-1: true initially, or for the
  /// semi-naive continuation any round before the last naive one), added by the binding
  /// order[by] of rule `rule`.
  struct Stamp {
    int round = -1;
    std::uint32_t rule = 0;
    std::size_t by = 0;
  };

  /// Relaxed reachability in rounds over every rule, each enumerating all its bindings against
  /// the facts reached so far. Facts a rule adds are seen at once by the rules after it and by
  /// its own later bindings (in enumeration order) in the same round; that fixes the order of
  /// `order`, which decides the ground task's order. A round costs a full enumeration however
  /// few facts it adds, and a task needs as many rounds as its longest chain of new facts (80
  /// on a reversed tower of 80 blocks), so under `Auto` the rounds turn semi-naive once a round
  /// has cost more than the whole continuation would if that round's facts were the last: the
  /// switch then pays even when the next naive round would have found nothing, which is the
  /// last round of every task and most of what a large task that needs two rounds does. On the
  /// paper's domains (two to four rounds, under a hundred bindings) and on wide tasks whose
  /// first round reaches most facts (gripper), no round is that costly.
  std::vector<AtomKey> reach(detail::Fixpoint mode, detail::FixpointTrace& trace, BindingMap<char>& found,
                             Order& order) {
    using Mode = detail::Fixpoint::Mode;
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

  /// Whether the semi-naive continuation, if `fresh` held the last new facts, would cost less
  /// than `round_cost` enumeration steps: `fixed_cost` (setting up the joins and stamping the
  /// facts reached, one step each), then joining each fact of `fresh` with every rule literal
  /// over its predicate.
  [[nodiscard]] bool continuation_costs_less_than(std::size_t round_cost, std::size_t fixed_cost,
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

  /// Per predicate: the enumeration steps of joining one fact of it, summed over the rule
  /// literals over it, counted as enumerate() counts them (the candidates of each free variable
  /// at every binding of the free variables before it) but unpruned: an upper bound, close on
  /// the tasks measured, where the last free variable's candidates dominate.
  void estimate_joins() {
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

  /// The size of what plan_joins() builds, in literals and variables: what the semi-naive
  /// rounds cost before they find anything.
  [[nodiscard]] std::size_t join_setup_size() const {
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

  /// Continues the naive rounds semi-naively, with the same bindings in the same order: each
  /// rule is joined against a fact once, when the fact is first reached — the rule's literals
  /// over the fact's predicate bind their variables to its arguments and only the remaining
  /// variables are enumerated. `start` holds the facts reached so far, `fresh` those of them
  /// the last naive round added (with their stamps); `from_scratch` starts before the first
  /// round instead, with the bindings that hold in the initial state.
  /// The naive order is kept by computing when the naive rounds would find each binding — the
  /// round, then the rule, then the binding in enumeration order — and releasing bindings in
  /// that order from a priority queue. A binding's naive time follows from the times of its
  /// facts, and is later than each of them, so every fact is stamped with the time of its first
  /// adder before any binding that needs it is timed (as in Knuth's generalisation of Dijkstra).
  /// A binding still to be found after the last naive round needs a fact of that round (else
  /// that round would have found it), so the facts of earlier rounds need no stamp.
  std::vector<AtomKey> semi_naive(const std::unordered_set<AtomKey>& start,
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

  /// How a rule is joined with a new fact over one of its positive fluent literals: the
  /// literal's variables first (bound by the fact), then the rule's others in their order, each
  /// check filed where its last variable in that order is bound. Checking what the fact decides
  /// before enumerating anything prunes most joins at once.
  struct JoinPlan {
    std::size_t rule = 0;
    const CompiledLiteral* literal = nullptr;
    std::vector<int> order;                                  ///< variables, in enumeration order
    std::size_t bound = 0;                                   ///< how many of them the fact binds
    std::vector<std::vector<const CompiledLiteral*>> checks;  ///< by position in `order`
  };

  void plan_joins() {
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

  /// Binds the variables of the plan's literal to the fact arguments `args`: false when a
  /// constant, a variable's type or a repeated variable does not match.
  bool bind(const JoinPlan& plan, const std::vector<int>& args, std::vector<int>& b) const {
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

  /// Emits the bindings that extend the plan's bound variables, in the plan's order.
  template <typename Reached, typename Emit>
  void join(const JoinPlan& plan, std::size_t k, std::vector<int>& b, const Reached& reached, Emit&& emit) const {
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

  static void normalise(std::vector<int>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }

  [[nodiscard]] int lookup(AtomKey k) const {
    const auto it = index_.find(k);
    return it == index_.end() ? -1 : it->second;
  }

  /// Adds every instance of a non-simple effect to the ground action it belongs to: as a
  /// simple effect when its condition is empty or implied by the precondition, else as a
  /// conditional effect (instances with the same condition share one).
  void attach_effects(const Order& order,
                      const BindingMap<int>& action_of_binding, GroundTask& task) const {
    for (const auto& [ri, b] : order) {
      const Rule& rule = rules_[ri];
      if (rule.effect < 0) continue;
      const CompiledAction& ca = actions_[rule.action];
      const std::vector<int> prefix(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(rules_[ca.rule].candidates.size()));
      const int* index = action_of_binding.find(ca.rule, prefix, key_if_narrow(ca.rule, prefix), rules_[ca.rule].wide);
      if (!index) continue;  // the action was dropped (contradictory precondition)
      GroundAction& g = task.actions[static_cast<std::size_t>(*index)];
      const CompiledEffect& ce = ca.effects[static_cast<std::size_t>(rule.effect)];
      ConditionalEffect e;
      bool never = false;
      for (const auto& l : ce.fluent_condition) {
        const int f = lookup(key_of(l, b));
        if (!l.negated) {
          if (std::binary_search(g.pre_neg.begin(), g.pre_neg.end(), f)) never = true;
          else if (!std::binary_search(g.pre.begin(), g.pre.end(), f)) e.pre.push_back(f);
        } else if (f >= 0) {
          if (std::binary_search(g.pre.begin(), g.pre.end(), f)) never = true;
          else if (!std::binary_search(g.pre_neg.begin(), g.pre_neg.end(), f)) e.pre_neg.push_back(f);
        }
      }
      const int fact = lookup(key_of(ce.literal, b));
      if (never || fact < 0) continue;  // never fires, or deletes an atom that is never true
      normalise(e.pre);
      normalise(e.pre_neg);
      std::vector<int> both;
      std::set_intersection(e.pre.begin(), e.pre.end(), e.pre_neg.begin(), e.pre_neg.end(), std::back_inserter(both));
      if (!both.empty()) continue;
      if (e.pre.empty() && e.pre_neg.empty()) {
        (ce.literal.negated ? g.del : g.add).push_back(fact);
        continue;
      }
      auto same = std::find_if(g.conditional.begin(), g.conditional.end(), [&](const ConditionalEffect& x) {
        return x.pre == e.pre && x.pre_neg == e.pre_neg;
      });
      if (same == g.conditional.end()) {
        g.conditional.push_back(std::move(e));
        same = g.conditional.end() - 1;
      }
      (ce.literal.negated ? same->del : same->add).push_back(fact);
    }
  }

  /// Sorted, unique effect lists; an atom both added and deleted by the same effect stays true.
  static void finish_effects(GroundAction& g) {
    auto add_wins = [](std::vector<int>& add, std::vector<int>& del) {
      normalise(add);
      normalise(del);
      std::vector<int> rest;
      std::set_difference(del.begin(), del.end(), add.begin(), add.end(), std::back_inserter(rest));
      del = std::move(rest);
    };
    add_wins(g.add, g.del);
    for (auto& e : g.conditional) add_wins(e.add, e.del);
  }

  /// The action's cost under (:metric minimize (total-cost)): the sum of its increases.
  int cost_of(const NormalAction& na, const GroundAction& g) const {
    long long total = 0;
    for (const auto& term : na.schema->cost) {
      if (term.number) {
        total += *term.number;
        continue;
      }
      std::string name = "(" + term.function.predicate;
      for (const auto& x : term.function.args) {
        std::string v = x;
        for (std::size_t k = 0; k < na.schema->params.size(); ++k)
          if (na.schema->params[k].name == x) v = g.args[k];
        name += " " + v;
      }
      name += ")";
      const auto it = p_.function_values.find(name);
      if (it == p_.function_values.end())
        throw pddl::PddlError(term.where, "the cost of " + g.str() + " needs " + name + ", which the :init of '" +
                                              p_.file + "' does not give");
      total += it->second;
    }
    if (total > 1000000000LL) throw pddl::PddlError(na.schema->where, "the cost of " + g.str() + " exceeds 10^9");
    return static_cast<int>(total);
  }

  /// The goal disjuncts over reachable facts; several are compiled into zero-cost internal
  /// actions that add one goal fact, so the search and heuristics see a conjunctive goal.
  void ground_goal(GroundTask& task) const {
    std::vector<std::pair<std::vector<int>, std::vector<int>>> cases;
    for (const auto& disjunct : normal_.goal) {
      std::vector<int> pos, neg;
      bool possible = true;
      for (const auto& l : disjunct) {
        if (l.atom.is_equality()) {  // decided here: the normaliser leaves conjunctive goals as written
          if ((l.atom.args[0] == l.atom.args[1]) == l.negated) possible = false;
          continue;
        }
        const AtomKey k = key_of_ground(l.atom);
        if (!fluent_[predicate_of(k)]) {  // static: decided by the initial state
          if ((init_.count(k) > 0) == l.negated) possible = false;
          continue;
        }
        const int f = lookup(k);
        if (!l.negated) {
          if (f < 0) possible = false;
          else pos.push_back(f);
        } else if (f >= 0) {
          neg.push_back(f);
        }
      }
      if (!possible) continue;
      normalise(pos);
      normalise(neg);
      if (pos.empty() && neg.empty()) {  // a disjunct that always holds: so does the goal
        cases.assign(1, {});
        break;
      }
      cases.emplace_back(std::move(pos), std::move(neg));
    }
    if (cases.empty()) {
      task.unreachable_goal = true;
      return;
    }
    if (cases.size() == 1) {
      task.goal_pos = std::move(cases.front().first);
      task.goal_neg = std::move(cases.front().second);
      return;
    }
    const int goal = task.num_facts();
    task.facts.emplace_back(kGoalFact);
    for (auto& [pos, neg] : cases) {
      GroundAction g;
      g.name = "reach-goal";
      g.internal = true;
      g.cost = 0;
      g.pre = std::move(pos);
      g.pre_neg = std::move(neg);
      g.add = {goal};
      task.actions.push_back(std::move(g));
    }
    task.goal_pos = {goal};
  }

  [[nodiscard]] std::size_t predicate_of(AtomKey k) const {
    return static_cast<std::size_t>(k % predicates_.size());
  }

  // Key layout: arguments in base N, predicate as the lowest digit, so the predicate of a key
  // can be read without knowing its arity.
  [[nodiscard]] AtomKey encode(int predicate, const std::vector<int>& objs) const {
    AtomKey k = 0;
    for (int o : objs) k = k * num_objects_ + static_cast<AtomKey>(o);
    return k * predicates_.size() + static_cast<AtomKey>(predicate);
  }

  [[nodiscard]] std::string name_of(AtomKey k) const {
    const std::size_t pi = predicate_of(k);
    const auto& pr = predicates_[pi];
    AtomKey rest = k / predicates_.size();
    AtomKey place = 1;  // the first argument is the most significant digit
    for (std::size_t i = 1; i < pr.params.size(); ++i) place *= num_objects_;
    std::string s = "(";
    s += pr.name;
    for (std::size_t i = 0; i < pr.params.size(); ++i) {
      s += ' ';
      s += p_.objects[static_cast<std::size_t>(rest / place)].name;
      rest %= place;
      place /= num_objects_;
    }
    s += ')';
    return s;
  }

  [[nodiscard]] AtomKey key_of_ground(const pddl::Atom& a) const {
    std::vector<int> objs;
    objs.reserve(a.args.size());
    for (const auto& n : a.args) objs.push_back(object_index_.at(n));
    return encode(predicate_index_.at(a.predicate), objs);
  }

  [[nodiscard]] AtomKey key_of(const CompiledLiteral& l, const std::vector<int>& binding) const {
    AtomKey k = 0;
    for (Arg a : l.args)
      k = k * num_objects_ + static_cast<AtomKey>(a >= 0 ? binding[static_cast<std::size_t>(a)] : -1 - a);
    return k * predicates_.size() + static_cast<AtomKey>(l.predicate);
  }

  /// A binding of rule `ri` as one number (variables in base N, rule as lowest digit).
  [[nodiscard]] AtomKey key_if_narrow(std::size_t ri, const std::vector<int>& b) const {
    return rules_[ri].wide ? 0 : binding_key(ri, b);
  }

  [[nodiscard]] AtomKey binding_key(std::size_t ri, const std::vector<int>& b) const {
    AtomKey k = 0;
    for (int o : b) k = k * num_objects_ + static_cast<AtomKey>(o);
    return k * rules_.size() + ri;
  }

  CompiledLiteral compile(const pddl::Atom& atom, bool negated, const std::vector<pddl::TypedName>& vars) const {
    CompiledLiteral l;
    l.negated = negated;
    l.predicate = atom.is_equality() ? -1 : predicate_index_.at(atom.predicate);
    l.is_static = atom.is_equality() || !fluent_[static_cast<std::size_t>(l.predicate)];
    for (const auto& arg : atom.args) {
      // innermost binding wins: search from the back (effect variables may shadow parameters)
      const auto it = std::find_if(vars.rbegin(), vars.rend(), [&](const pddl::TypedName& t) { return t.name == arg; });
      l.args.push_back(it != vars.rend() ? static_cast<int>(vars.rend() - it) - 1 : -1 - object_index_.at(arg));
    }
    return l;
  }

  /// Files `l` under the depth at which its last variable is bound, when it can prune a
  /// relaxed enumeration (static literals, positive fluent ones).
  static void add_check(Rule& r, const CompiledLiteral& l) {
    if (!l.is_static && l.negated) return;
    int last = 0;
    for (Arg arg : l.args)
      if (arg >= 0) last = std::max(last, arg + 1);
    r.checks[static_cast<std::size_t>(last)].push_back(l);
  }

  const std::vector<int>& objects_of(const std::string& type) {
    auto [it, fresh] = objects_of_type_.try_emplace(type);
    if (fresh) {
      for (std::size_t o = 0; o < p_.objects.size(); ++o)
        if (d_.is_subtype(p_.objects[o].type, type)) it->second.push_back(static_cast<int>(o));
    }
    return it->second;
  }

  void compile() {
    actions_.reserve(normal_.actions.size());
    for (const auto& na : normal_.actions) {
      CompiledAction ca;
      ca.normal = &na;
      ca.rule = rules_.size();
      Rule rule;
      rule.action = actions_.size();
      const auto& params = na.parameters();
      for (const auto& prm : params) rule.candidates.push_back(objects_of(prm.type));
      rule.checks.resize(params.size() + 1);
      na.for_each_precondition([&](const pddl::Atom& atom, bool negated) {
        CompiledLiteral l = compile(atom, negated, params);
        add_check(rule, l);
        if (!l.is_static) ca.fluent_pre.push_back(std::move(l));
      });
      std::vector<Rule> effect_rules;
      for (const auto& e : na.effects) {
        const pddl::Literal& lit = e.literal();
        const auto& evars = e.variables();
        if (evars.empty() && e.condition.empty()) {
          (lit.negated ? ca.del : ca.add).push_back(compile(lit.atom, false, params));
          continue;
        }
        std::vector<pddl::TypedName> vars = params;
        vars.insert(vars.end(), evars.begin(), evars.end());
        Rule er;
        er.action = actions_.size();
        er.effect = static_cast<int>(ca.effects.size());
        er.candidates = rule.candidates;
        for (const auto& v : evars) er.candidates.push_back(objects_of(v.type));
        er.checks.resize(vars.size() + 1);
        // the action's own checks come first (same variable indices), then the condition's
        for (std::size_t k = 0; k < rule.checks.size(); ++k) er.checks[k] = rule.checks[k];
        CompiledEffect ce;
        for (const auto& c : e.condition) {
          CompiledLiteral l = compile(c.atom, c.negated, vars);
          add_check(er, l);
          if (!l.is_static) ce.fluent_condition.push_back(std::move(l));
        }
        ce.literal = compile(lit.atom, false, vars);
        ce.literal.negated = lit.negated;
        if (!lit.negated) er.adds.push_back(ce.literal);
        ca.effects.push_back(std::move(ce));
        effect_rules.push_back(std::move(er));
      }
      rules_.push_back(std::move(rule));
      for (auto& er : effect_rules) rules_.push_back(std::move(er));
      actions_.push_back(std::move(ca));
    }
  }

  /// Strata of the derived predicates: a rule's head is at least as high as the derived
  /// predicates its body uses positively and higher than those it uses negatively.
  void stratify() {
    std::unordered_map<std::string, int> stratum;
    for (const auto& ax : normal_.axioms) stratum[ax.head.predicate] = 0;
    const int limit = static_cast<int>(stratum.size());
    for (bool changed = true; changed;) {
      changed = false;
      for (const auto& ax : normal_.axioms) {
        int& h = stratum[ax.head.predicate];
        for (const auto& l : ax.body) {
          const auto it = stratum.find(l.atom.predicate);
          if (it == stratum.end()) continue;
          const int need = it->second + (l.negated ? 1 : 0);
          if (need <= h) continue;
          h = need;
          changed = true;
          if (h > limit)
            throw pddl::PddlError(ax.where, "derived predicate '" + ax.head.predicate +
                                                        "' depends negatively on itself through its rules "
                                                        "(the axioms cannot be stratified)");
        }
      }
    }
    for (const auto& [name, k] : stratum) stratum_of_[predicate_index_.at(name)] = k;
  }

  void compile_axioms() {
    stratify();
    for (std::size_t i = 0; i < normal_.axioms.size(); ++i) {
      const NormalAxiom& ax = normal_.axioms[i];
      Rule rule;
      rule.axiom = static_cast<int>(i);
      for (const auto& prm : ax.params) rule.candidates.push_back(objects_of(prm.type));
      rule.checks.resize(ax.params.size() + 1);
      std::vector<CompiledLiteral> fluent_body;
      for (const auto& lit : ax.body) {
        CompiledLiteral l = compile(lit.atom, lit.negated, ax.params);
        add_check(rule, l);
        if (!l.is_static) fluent_body.push_back(std::move(l));
      }
      rule.adds.push_back(compile(ax.head, false, ax.params));
      axiom_body_.push_back(std::move(fluent_body));
      rules_.push_back(std::move(rule));
    }
  }

  void ground_axiom(const Rule& rule, const std::vector<int>& b, GroundTask& task) const {
    GroundAxiom g;
    for (const auto& l : axiom_body_[static_cast<std::size_t>(rule.axiom)]) {
      const int f = lookup(key_of(l, b));
      if (!l.negated) g.pre.push_back(f);
      else if (f >= 0) g.pre_neg.push_back(f);
    }
    normalise(g.pre);
    normalise(g.pre_neg);
    std::vector<int> both;
    std::set_intersection(g.pre.begin(), g.pre.end(), g.pre_neg.begin(), g.pre_neg.end(), std::back_inserter(both));
    if (!both.empty()) return;
    const CompiledLiteral& head = rule.adds.front();
    g.head = lookup(key_of(head, b));
    g.stratum = stratum_of_.at(head.predicate);
    task.axioms.push_back(std::move(g));
  }

  template <typename Reached>
  [[nodiscard]] bool holds(const CompiledLiteral& l, const std::vector<int>& b, const Reached& reached) const {
    if (l.predicate < 0) {
      auto val = [&](Arg a) { return a >= 0 ? b[static_cast<std::size_t>(a)] : -1 - a; };
      return (val(l.args[0]) == val(l.args[1])) != l.negated;
    }
    const AtomKey k = key_of(l, b);
    if (l.is_static) return init_.count(k) != l.negated;
    return reached.count(k) > 0;  // only positive fluent literals are checked here
  }

  template <typename Reached, typename Emit>
  void enumerate(const Rule& r, std::size_t depth, std::vector<int>& b, const Reached& reached, Emit&& emit) const {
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

  const pddl::Domain& d_;
  const pddl::Problem& p_;
  NormalTask normal_;
  std::vector<pddl::PredicateDecl> predicates_;
  std::unordered_map<std::string, int> object_index_;
  std::unordered_map<std::string, int> predicate_index_;
  AtomKey num_objects_ = 1;
  std::vector<bool> fluent_;
  std::unordered_set<AtomKey> init_;
  std::unordered_map<std::string, std::vector<int>> objects_of_type_;
  std::vector<Rule> rules_;
  std::vector<CompiledAction> actions_;
  std::vector<std::vector<CompiledLiteral>> axiom_body_;  ///< per normal axiom: its fluent body literals
  std::unordered_map<int, int> stratum_of_;               ///< derived predicate -> stratum
  std::unordered_map<AtomKey, int> index_;
  mutable std::size_t round_steps_ = 0;  ///< steps of enumerate() in this naive round: what the switch weighs
  std::vector<double> join_steps_;       ///< per predicate: estimated steps of joining one of its facts
  std::vector<std::vector<JoinPlan>> joins_;  ///< per predicate: the joins a new fact of it starts
};

}  // namespace

GroundTask ground(const pddl::Domain& domain, const pddl::Problem& problem) {
  detail::FixpointTrace trace;
  return Grounder(domain, problem).run(detail::Fixpoint::automatic(), trace);
}

namespace detail {

GroundTask ground(const pddl::Domain& domain, const pddl::Problem& problem, Fixpoint mode, FixpointTrace* trace) {
  if (mode.mode == Fixpoint::Mode::SwitchAfter && mode.switch_after < 0)
    throw std::invalid_argument("ground: a negative number of naive rounds before the switch");
  FixpointTrace local;
  if (trace) *trace = {};
  return Grounder(domain, problem).run(mode, trace ? *trace : local);
}

}  // namespace detail

}  // namespace octamp::planning
