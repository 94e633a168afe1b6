#include "core/planning/grounder.hpp"

#include <algorithm>
#include <iterator>
#include <map>
#include <set>
#include <stdexcept>

#include "core/pddl/pddl_error.hpp"
#include "core/planning/grounder_rules.hpp"
#include "core/planning/grounder_testing.hpp"
#include "core/planning/normalizer.hpp"

namespace octamp::planning {

namespace detail {

namespace {

/// The fact that a compiled disjunctive goal adds; not an atom any domain can name.
const char* const kGoalFact = "<goal reached>";

}  // namespace

Grounder::Grounder(const pddl::Domain& d, const pddl::Problem& p) : d_(d), p_(p), normal_(normalize(d, p)) {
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

GroundTask Grounder::run(Fixpoint mode, FixpointTrace& trace) {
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

void Grounder::compile() {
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

CompiledLiteral Grounder::compile(const pddl::Atom& atom, bool negated,
                                  const std::vector<pddl::TypedName>& vars) const {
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

void Grounder::add_check(Rule& r, const CompiledLiteral& l) {
  if (!l.is_static && l.negated) return;
  int last = 0;
  for (Arg arg : l.args)
    if (arg >= 0) last = std::max(last, arg + 1);
  r.checks[static_cast<std::size_t>(last)].push_back(l);
}

const std::vector<int>& Grounder::objects_of(const std::string& type) {
  auto [it, fresh] = objects_of_type_.try_emplace(type);
  if (fresh) {
    for (std::size_t o = 0; o < p_.objects.size(); ++o)
      if (d_.is_subtype(p_.objects[o].type, type)) it->second.push_back(static_cast<int>(o));
  }
  return it->second;
}

void Grounder::stratify() {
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

void Grounder::compile_axioms() {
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

void Grounder::normalise(std::vector<int>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

int Grounder::lookup(AtomKey k) const {
  const auto it = index_.find(k);
  return it == index_.end() ? -1 : it->second;
}

AtomKey Grounder::key_of_ground(const pddl::Atom& a) const {
  std::vector<int> objs;
  objs.reserve(a.args.size());
  for (const auto& n : a.args) objs.push_back(object_index_.at(n));
  return encode(predicate_index_.at(a.predicate), objs);
}

std::string Grounder::name_of(AtomKey k) const {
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

void Grounder::ground_axiom(const Rule& rule, const std::vector<int>& b, GroundTask& task) const {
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

void Grounder::attach_effects(const Order& order, const BindingMap<int>& action_of_binding, GroundTask& task) const {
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

void Grounder::finish_effects(GroundAction& g) {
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

int Grounder::cost_of(const NormalAction& na, const GroundAction& g) const {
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

void Grounder::ground_goal(GroundTask& task) const {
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

GroundTask ground(const pddl::Domain& domain, const pddl::Problem& problem, Fixpoint mode, FixpointTrace* trace) {
  if (mode.mode == Fixpoint::Mode::SwitchAfter && mode.switch_after < 0)
    throw std::invalid_argument("ground: a negative number of naive rounds before the switch");
  FixpointTrace local;
  if (trace) *trace = {};
  return Grounder(domain, problem).run(mode, trace ? *trace : local);
}

}  // namespace detail

GroundTask ground(const pddl::Domain& domain, const pddl::Problem& problem) {
  detail::FixpointTrace trace;
  return detail::Grounder(domain, problem).run(detail::Fixpoint::automatic(), trace);
}

}  // namespace octamp::planning
