#pragma once
// The grounder's working state, shared by its two halves: grounder.cpp compiles the normalised
// task into rules and turns the bindings reached into the ground task; grounder_fixpoint.cpp
// computes which bindings relaxed reachability reaches (naive rounds, then semi-naive joins).
// Internal to the grounder; grounder.hpp is the API.

#include <cstdint>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "core/pddl/ast.hpp"
#include "core/planning/ground_task.hpp"
#include "core/planning/grounder_testing.hpp"
#include "core/planning/normalizer.hpp"

namespace octamp::planning::detail {

/// A ground atom as one number (Grounder::encode gives the layout).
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

/// An action rule's literals as building its ground actions needs them.
struct CompiledAction {
  const NormalAction* normal = nullptr;
  std::size_t rule = 0;
  std::vector<CompiledLiteral> fluent_pre;  ///< for building the ground action
  std::vector<CompiledLiteral> add;         ///< simple effects
  std::vector<CompiledLiteral> del;
  std::vector<CompiledEffect> effects;
};

/// Lifted PDDL -> GroundTask for one domain and problem (see grounder.hpp).
class Grounder {
 public:
  Grounder(const pddl::Domain& d, const pddl::Problem& p);

  /// Compiles the task, reaches its fixpoint in `mode` and instantiates what was reached.
  GroundTask run(Fixpoint mode, FixpointTrace& trace);

 private:
  using Order = std::vector<std::pair<std::size_t, std::vector<int>>>;

  /// When the naive rounds first have a fact: in round `round` (-1: true initially, or for the
  /// semi-naive continuation any round before the last naive one), added by the binding
  /// order[by] of rule `rule`.
  struct Stamp {
    int round = -1;
    std::uint32_t rule = 0;
    std::size_t by = 0;
  };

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

  /// Rules that can add a fact take part in the fixpoint; delete-only effects cannot.
  static bool in_fixpoint(const Rule& r) { return r.effect < 0 || !r.adds.empty(); }

  [[nodiscard]] const std::vector<CompiledLiteral>& adds_of(const Rule& r) const {
    return r.effect < 0 && r.axiom < 0 ? actions_[r.action].add : r.adds;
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

  // Compiling the task into rules (grounder.cpp).

  /// One rule per normal action, followed by one per non-simple effect of it.
  void compile();

  /// `atom` over `vars` (innermost last), its arguments as variable indices or objects.
  CompiledLiteral compile(const pddl::Atom& atom, bool negated, const std::vector<pddl::TypedName>& vars) const;

  /// Files `l` under the depth at which its last variable is bound, when it can prune a
  /// relaxed enumeration (static literals, positive fluent ones).
  static void add_check(Rule& r, const CompiledLiteral& l);

  /// The objects of `type` and its subtypes, computed once per type.
  const std::vector<int>& objects_of(const std::string& type);

  /// Strata of the derived predicates: a rule's head is at least as high as the derived
  /// predicates its body uses positively and higher than those it uses negatively.
  void stratify();

  /// One rule per derived-predicate rule, its head as the fact it adds.
  void compile_axioms();

  // Relaxed reachability (grounder_fixpoint.cpp).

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
  std::vector<AtomKey> reach(Fixpoint mode, FixpointTrace& trace, BindingMap<char>& found, Order& order);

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
                                  BindingMap<char>& found, Order& order);

  /// Delete-only effects add nothing, so they are enumerated once, against the fixpoint;
  /// returns the reached atoms, sorted.
  template <typename Reached>
  std::vector<AtomKey> finish_fixpoint(const Reached& reached, BindingMap<char>& found, Order& order) const;

  /// Whether the semi-naive continuation, if `fresh` held the last new facts, would cost less
  /// than `round_cost` enumeration steps: `fixed_cost` (setting up the joins and stamping the
  /// facts reached, one step each), then joining each fact of `fresh` with every rule literal
  /// over its predicate.
  [[nodiscard]] bool continuation_costs_less_than(std::size_t round_cost, std::size_t fixed_cost,
                                                  const std::vector<std::pair<AtomKey, Stamp>>& fresh);

  /// Per predicate: the enumeration steps of joining one fact of it, summed over the rule
  /// literals over it, counted as enumerate() counts them (the candidates of each free variable
  /// at every binding of the free variables before it) but unpruned: an upper bound, close on
  /// the tasks measured, where the last free variable's candidates dominate.
  void estimate_joins();

  /// The size of what plan_joins() builds, in literals and variables: what the semi-naive
  /// rounds cost before they find anything.
  [[nodiscard]] std::size_t join_setup_size() const;

  /// Files a JoinPlan under the predicate of each positive fluent literal of each fixpoint rule.
  void plan_joins();

  /// Binds the variables of the plan's literal to the fact arguments `args`: false when a
  /// constant, a variable's type or a repeated variable does not match.
  bool bind(const JoinPlan& plan, const std::vector<int>& args, std::vector<int>& b) const;

  /// Emits the bindings that extend the plan's bound variables, in the plan's order.
  template <typename Reached, typename Emit>
  void join(const JoinPlan& plan, std::size_t k, std::vector<int>& b, const Reached& reached, Emit&& emit) const;

  /// Whether `l` holds under binding `b`: an equality by the binding, a static literal by the
  /// initial state, a positive fluent one by `reached`.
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

  /// Emits, in enumeration order, every binding of `r` from variable `depth` on whose checks
  /// hold against `reached`.
  template <typename Reached, typename Emit>
  void enumerate(const Rule& r, std::size_t depth, std::vector<int>& b, const Reached& reached, Emit&& emit) const;

  // The ground task from the bindings reached (grounder.cpp).

  /// Sorted and unique.
  static void normalise(std::vector<int>& v);

  /// The fact index of key `k`, or -1 for an atom that is never reached.
  [[nodiscard]] int lookup(AtomKey k) const;

  /// The key of a ground atom of the problem file.
  [[nodiscard]] AtomKey key_of_ground(const pddl::Atom& a) const;

  /// The atom of key `k` as text, "(pred a b)".
  [[nodiscard]] std::string name_of(AtomKey k) const;

  /// Adds the ground axiom of binding `b` of axiom rule `rule`, unless its body contradicts itself.
  void ground_axiom(const Rule& rule, const std::vector<int>& b, GroundTask& task) const;

  /// Adds every instance of a non-simple effect to the ground action it belongs to: as a
  /// simple effect when its condition is empty or implied by the precondition, else as a
  /// conditional effect (instances with the same condition share one).
  void attach_effects(const Order& order, const BindingMap<int>& action_of_binding, GroundTask& task) const;

  /// Sorted, unique effect lists; an atom both added and deleted by the same effect stays true.
  static void finish_effects(GroundAction& g);

  /// The action's cost under (:metric minimize (total-cost)): the sum of its increases.
  int cost_of(const NormalAction& na, const GroundAction& g) const;

  /// The goal disjuncts over reachable facts; several are compiled into zero-cost internal
  /// actions that add one goal fact, so the search and heuristics see a conjunctive goal.
  void ground_goal(GroundTask& task) const;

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

}  // namespace octamp::planning::detail
