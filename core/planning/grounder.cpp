#include "core/planning/grounder.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

namespace octamp::planning {

namespace {

using AtomKey = std::uint64_t;

/// A lifted argument: a parameter index (>= 0) or a fixed object (encoded as -1 - object).
using Arg = int;

/// A precompiled literal of an action schema.
struct CompiledLiteral {
  int predicate = -1;  ///< -1 for equality
  std::vector<Arg> args;
  bool negated = false;
  bool is_static = false;
};

struct CompiledAction {
  const pddl::ActionSchema* schema = nullptr;
  std::vector<std::vector<int>> candidates;       ///< objects allowed per parameter (by type)
  std::vector<std::vector<CompiledLiteral>> checks;  ///< literals fully bound after binding param k (k+1), index 0 = no params
  std::vector<CompiledLiteral> add;
  std::vector<CompiledLiteral> del;
  std::vector<CompiledLiteral> fluent_pre;  ///< for building the ground action
};

class Grounder {
 public:
  Grounder(const pddl::Domain& d, const pddl::Problem& p) : d_(d), p_(p) {
    for (std::size_t i = 0; i < p.objects.size(); ++i) object_index_[p.objects[i].name] = static_cast<int>(i);
    for (std::size_t i = 0; i < d.predicates.size(); ++i) predicate_index_[d.predicates[i].name] = static_cast<int>(i);
    num_objects_ = std::max<std::uint64_t>(1, p.objects.size());
    fluent_.assign(d.predicates.size(), false);
    for (const auto& a : d.actions) {
      for (const auto& e : a.add) fluent_[static_cast<std::size_t>(predicate_index_.at(e.predicate))] = true;
      for (const auto& e : a.del) fluent_[static_cast<std::size_t>(predicate_index_.at(e.predicate))] = true;
    }
    // The key packs predicate and arguments in base num_objects; make sure it fits 64 bits.
    for (const auto& pr : d.predicates) {
      long double range = static_cast<long double>(d.predicates.size());
      for (std::size_t k = 0; k < pr.params.size(); ++k) range *= static_cast<long double>(num_objects_);
      if (range > 1.8e19L)
        throw std::invalid_argument("predicate '" + pr.name + "' has too many arguments to ground over " +
                                    std::to_string(p.objects.size()) + " objects");
    }
    for (const auto& a : d.actions) {
      long double range = static_cast<long double>(std::max<std::size_t>(1, d.actions.size()));
      for (std::size_t k = 0; k < a.params.size(); ++k) range *= static_cast<long double>(num_objects_);
      if (range > 1.8e19L)
        throw std::invalid_argument("action '" + a.name + "' has too many parameters to ground over " +
                                    std::to_string(p.objects.size()) + " objects");
    }
    for (const auto& a : p.init) init_.insert(key_of_ground(a));
  }

  GroundTask run() {
    compile_actions();
    std::unordered_set<AtomKey> reached(4 * init_.size() + 64);
    for (AtomKey k : init_)
      if (fluent_[predicate_of(k)]) reached.insert(k);

    // Relaxed reachability fixpoint; each round enumerates bindings against the facts reached so far.
    std::unordered_set<AtomKey> found(256);
    std::vector<std::pair<std::size_t, std::vector<int>>> order;  // deterministic action order
    bool changed = true;
    while (changed) {
      changed = false;
      for (std::size_t ai = 0; ai < actions_.size(); ++ai) {
        std::vector<int> binding(actions_[ai].schema->params.size(), -1);
        enumerate(actions_[ai], 0, binding, reached, [&](const std::vector<int>& b) {
          if (!found.insert(binding_key(ai, b)).second) return;
          order.emplace_back(ai, b);
          for (const auto& e : actions_[ai].add)
            if (reached.insert(key_of(e, b)).second) changed = true;
        });
      }
    }

    // Dense fact indices over reachable fluent atoms, ordered by key for determinism.
    std::vector<AtomKey> keys(reached.begin(), reached.end());
    std::sort(keys.begin(), keys.end());
    std::unordered_map<AtomKey, int> index;
    GroundTask task;
    for (AtomKey k : keys) {
      index[k] = static_cast<int>(task.facts.size());
      task.facts.push_back(name_of(k));
    }
    auto lookup = [&](AtomKey k) {
      const auto it = index.find(k);
      return it == index.end() ? -1 : it->second;
    };
    for (AtomKey k : init_) {
      const int f = lookup(k);
      if (f >= 0) task.init.push_back(f);
    }
    std::sort(task.init.begin(), task.init.end());

    task.actions.reserve(order.size());
    for (const auto& [ai, b] : order) {
      const CompiledAction& ca = actions_[ai];
      GroundAction g;
      g.name = ca.schema->name;
      for (int o : b) g.args.push_back(p_.objects[static_cast<std::size_t>(o)].name);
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
      normalise(g.add);
      normalise(g.del);
      // add-after-delete: an atom both added and deleted ends up true
      std::vector<int> del;
      std::set_difference(g.del.begin(), g.del.end(), g.add.begin(), g.add.end(), std::back_inserter(del));
      g.del = std::move(del);
      // contradictory preconditions can never hold
      std::vector<int> both;
      std::set_intersection(g.pre.begin(), g.pre.end(), g.pre_neg.begin(), g.pre_neg.end(), std::back_inserter(both));
      if (!both.empty()) continue;
      task.actions.push_back(std::move(g));
    }

    for (const auto& l : p_.goal) {
      if (l.atom.is_equality()) {
        const bool same = l.atom.args[0] == l.atom.args[1];
        if (same == l.negated) task.unreachable_goal = true;
        continue;
      }
      const AtomKey k = key_of_ground(l.atom);
      const int pi = predicate_of(k);
      if (!fluent_[pi]) {  // static: decided by the initial state
        if (init_.count(k) == l.negated) task.unreachable_goal = true;
        continue;
      }
      const int f = lookup(k);
      if (!l.negated) {
        if (f < 0) task.unreachable_goal = true;
        else task.goal_pos.push_back(f);
      } else if (f >= 0) {
        task.goal_neg.push_back(f);
      }
    }
    normalise(task.goal_pos);
    normalise(task.goal_neg);
    return task;
  }

 private:
  static void normalise(std::vector<int>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }

  [[nodiscard]] std::size_t predicate_of(AtomKey k) const {
    return static_cast<std::size_t>(k % d_.predicates.size());
  }

  // Key layout: arguments in base N, predicate as the lowest digit, so the predicate of a key
  // can be read without knowing its arity.
  [[nodiscard]] AtomKey encode(int predicate, const std::vector<int>& objs) const {
    AtomKey k = 0;
    for (int o : objs) k = k * num_objects_ + static_cast<AtomKey>(o);
    return k * d_.predicates.size() + static_cast<AtomKey>(predicate);
  }

  [[nodiscard]] std::string name_of(AtomKey k) const {
    const std::size_t pi = predicate_of(k);
    const auto& pr = d_.predicates[pi];
    AtomKey rest = k / d_.predicates.size();
    std::vector<std::string> args(pr.params.size());
    for (std::size_t i = pr.params.size(); i-- > 0;) {
      args[i] = p_.objects[static_cast<std::size_t>(rest % num_objects_)].name;
      rest /= num_objects_;
    }
    std::string s = "(" + pr.name;
    for (const auto& a : args) s += " " + a;
    return s + ")";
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
    return k * d_.predicates.size() + static_cast<AtomKey>(l.predicate);
  }

  /// A binding of action `ai` as one number (parameters in base N, action as lowest digit).
  [[nodiscard]] AtomKey binding_key(std::size_t ai, const std::vector<int>& b) const {
    AtomKey k = 0;
    for (int o : b) k = k * num_objects_ + static_cast<AtomKey>(o);
    return k * actions_.size() + ai;
  }

  CompiledLiteral compile(const pddl::Atom& atom, bool negated, const pddl::ActionSchema& a) const {
    CompiledLiteral l;
    l.negated = negated;
    l.predicate = atom.is_equality() ? -1 : predicate_index_.at(atom.predicate);
    l.is_static = atom.is_equality() || !fluent_[static_cast<std::size_t>(l.predicate)];
    for (const auto& arg : atom.args) {
      const auto it = std::find_if(a.params.begin(), a.params.end(), [&](const pddl::TypedName& t) { return t.name == arg; });
      l.args.push_back(it != a.params.end() ? static_cast<int>(it - a.params.begin()) : -1 - object_index_.at(arg));
    }
    return l;
  }

  void compile_actions() {
    std::unordered_map<std::string, std::vector<int>> objects_of_type;  // each type resolved once
    for (const auto& a : d_.actions) {
      CompiledAction ca;
      ca.schema = &a;
      for (const auto& prm : a.params) {
        auto [it, fresh] = objects_of_type.try_emplace(prm.type);
        if (fresh) {
          for (std::size_t o = 0; o < p_.objects.size(); ++o)
            if (d_.is_subtype(p_.objects[o].type, prm.type)) it->second.push_back(static_cast<int>(o));
        }
        ca.candidates.push_back(it->second);
      }
      ca.checks.resize(a.params.size() + 1);
      for (const auto& lit : a.precondition) {
        CompiledLiteral l = compile(lit.atom, lit.negated, a);
        int last = 0;
        for (Arg arg : l.args)
          if (arg >= 0) last = std::max(last, arg + 1);
        // negative fluent literals cannot prune a relaxed enumeration; they go to the action only
        if (l.is_static || !l.negated) ca.checks[static_cast<std::size_t>(last)].push_back(l);
        if (!l.is_static) ca.fluent_pre.push_back(l);
      }
      for (const auto& e : a.add) ca.add.push_back(compile(e, false, a));
      for (const auto& e : a.del) ca.del.push_back(compile(e, false, a));
      actions_.push_back(std::move(ca));
    }
  }

  [[nodiscard]] bool holds(const CompiledLiteral& l, const std::vector<int>& b,
                           const std::unordered_set<AtomKey>& reached) const {
    if (l.predicate < 0) {
      auto val = [&](Arg a) { return a >= 0 ? b[static_cast<std::size_t>(a)] : -1 - a; };
      return (val(l.args[0]) == val(l.args[1])) != l.negated;
    }
    const AtomKey k = key_of(l, b);
    if (l.is_static) return init_.count(k) != l.negated;
    return reached.count(k) > 0;  // only positive fluent literals are checked here
  }

  template <typename Emit>
  void enumerate(const CompiledAction& ca, std::size_t depth, std::vector<int>& b,
                 const std::unordered_set<AtomKey>& reached, Emit&& emit) const {
    for (const auto& l : ca.checks[depth])
      if (!holds(l, b, reached)) return;
    if (depth == b.size()) {
      emit(b);
      return;
    }
    for (int o : ca.candidates[depth]) {
      b[depth] = o;
      enumerate(ca, depth + 1, b, reached, emit);
    }
    b[depth] = -1;
  }

  const pddl::Domain& d_;
  const pddl::Problem& p_;
  std::unordered_map<std::string, int> object_index_;
  std::unordered_map<std::string, int> predicate_index_;
  AtomKey num_objects_ = 1;
  std::vector<bool> fluent_;
  std::unordered_set<AtomKey> init_;
  std::vector<CompiledAction> actions_;
};

}  // namespace

GroundTask ground(const pddl::Domain& domain, const pddl::Problem& problem) {
  return Grounder(domain, problem).run();
}

}  // namespace octamp::planning
