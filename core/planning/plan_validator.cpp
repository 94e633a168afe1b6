#include "core/planning/plan_validator.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <sstream>

#include "core/pddl/lexer.hpp"
#include "core/pddl/pddl_error.hpp"

namespace octamp::planning {

std::string PlanStep::str() const {
  std::string s = "(" + action;
  for (const auto& a : args) s += " " + a;
  return s + ")";
}

namespace {

using Binding = std::map<std::string, std::string>;
using pddl::Condition;
using Kind = pddl::Condition::Kind;

std::string ground_atom(const pddl::Atom& a, const Binding& b) {
  std::string out = "(" + a.predicate;
  for (const auto& x : a.args) {
    const auto it = b.find(x);
    out += " " + (it == b.end() ? x : it->second);
  }
  return out + ")";
}

/// The condition as text with the bound variables replaced, for messages.
std::string ground_text(const Condition& c, const Binding& b) {
  if (c.kind == Kind::Atom) return ground_atom(c.atom, b);
  Condition copy = c;
  std::vector<Condition*> todo{&copy};
  while (!todo.empty()) {
    Condition* x = todo.back();
    todo.pop_back();
    if (x->kind == Kind::Atom) {
      for (auto& arg : x->atom.args) {
        const auto it = b.find(arg);
        if (it != b.end()) arg = it->second;
      }
    }
    for (auto& p : x->parts) todo.push_back(&p);
  }
  return copy.str();
}

std::vector<std::string> objects_of(const pddl::Domain& d, const pddl::Problem& p, const std::string& type) {
  std::vector<std::string> out;
  for (const auto& o : p.objects)
    if (d.is_subtype(o.type, type) && std::find(out.begin(), out.end(), o.name) == out.end()) out.push_back(o.name);
  return out;
}

/// Calls `f` with `b` extended by every binding of `vars` from index k on; stops early when
/// `f` returns false and returns false then.
template <typename F>
bool for_each_binding(const pddl::Domain& d, const pddl::Problem& p, const std::vector<pddl::TypedName>& vars,
                      std::size_t k, Binding& b, F&& f) {
  if (k == vars.size()) return f(b);
  const std::string& name = vars[k].name;
  const auto saved = b.find(name) == b.end() ? std::optional<std::string>() : std::optional<std::string>(b[name]);
  bool go_on = true;
  for (const auto& o : objects_of(d, p, vars[k].type)) {
    b[name] = o;
    if (!for_each_binding(d, p, vars, k + 1, b, f)) {
      go_on = false;
      break;
    }
  }
  if (saved) b[name] = *saved;
  else b.erase(name);
  return go_on;
}

bool holds(const pddl::Domain& d, const pddl::Problem& p, const Condition& c, Binding& b,
           const LiftedModel::State& s) {
  switch (c.kind) {
    case Kind::Atom:
      if (c.atom.is_equality()) {
        auto val = [&](const std::string& x) {
          const auto it = b.find(x);
          return it == b.end() ? x : it->second;
        };
        return val(c.atom.args[0]) == val(c.atom.args[1]);
      }
      return s.count(ground_atom(c.atom, b)) > 0;
    case Kind::Not: return !holds(d, p, c.parts.front(), b, s);
    case Kind::And:
      return std::all_of(c.parts.begin(), c.parts.end(), [&](const Condition& x) { return holds(d, p, x, b, s); });
    case Kind::Or:
      return std::any_of(c.parts.begin(), c.parts.end(), [&](const Condition& x) { return holds(d, p, x, b, s); });
    case Kind::Imply: return !holds(d, p, c.parts[0], b, s) || holds(d, p, c.parts[1], b, s);
    case Kind::Forall:
      return for_each_binding(d, p, c.vars, 0, b, [&](Binding& inner) { return holds(d, p, c.parts.front(), inner, s); });
    case Kind::Exists:
      return !for_each_binding(d, p, c.vars, 0, b, [&](Binding& inner) { return !holds(d, p, c.parts.front(), inner, s); });
  }
  return false;
}

}  // namespace

/// The derived predicates a condition uses, with whether some use is negative.
void derived_uses(const pddl::Domain& d, const Condition& c, bool negative, std::map<std::string, bool>& out) {
  if (c.kind == Kind::Atom) {
    if (d.is_derived(c.atom.predicate)) out[c.atom.predicate] = out[c.atom.predicate] || negative;
    return;
  }
  // not flips the polarity, and so does the condition of an imply
  for (std::size_t i = 0; i < c.parts.size(); ++i) {
    const bool flip = c.kind == Kind::Not || (c.kind == Kind::Imply && i == 0);
    derived_uses(d, c.parts[i], flip != negative, out);
  }
}

LiftedModel::LiftedModel(const pddl::Domain& d, const pddl::Problem& p) : d_(d), p_(p) {
  if (d.axioms.empty()) return;
  // predicate strata: as high as what a rule uses positively, above what it uses negatively
  std::map<std::string, int> stratum;
  for (const auto& ax : d.axioms) stratum[ax.head.predicate] = 0;
  std::vector<std::map<std::string, bool>> uses(d.axioms.size());
  for (std::size_t i = 0; i < d.axioms.size(); ++i) derived_uses(d, d.axioms[i].body, false, uses[i]);
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < d.axioms.size(); ++i) {
      int& h = stratum[d.axioms[i].head.predicate];
      for (const auto& [q, negative] : uses[i]) {
        const int need = stratum[q] + (negative ? 1 : 0);
        if (need > h) {
          h = need;
          changed = true;
          if (h > static_cast<int>(stratum.size()))
            throw pddl::PddlError(d.axioms[i].where, "the axioms cannot be stratified");
        }
      }
    }
  }
  for (const auto& ax : d.axioms) {
    const auto k = static_cast<std::size_t>(stratum[ax.head.predicate]);
    if (strata_.size() <= k) strata_.resize(k + 1);
    strata_[k].push_back(&ax);
  }
}

LiftedModel::State LiftedModel::with_derived(State s) const {
  if (strata_.empty()) return s;
  for (auto it = s.begin(); it != s.end();) {
    const std::string predicate = it->substr(1, it->find_first_of(" )") - 1);
    it = d_.is_derived(predicate) ? s.erase(it) : std::next(it);
  }
  for (const auto& rules : strata_) {
    for (bool changed = true; changed;) {
      changed = false;
      for (const pddl::Axiom* ax : rules) {
        Binding b;
        (void)for_each_binding(d_, p_, ax->params, 0, b, [&](Binding& full) {
          const std::string head = ground_atom(ax->head, full);
          if (!s.count(head) && holds(d_, p_, ax->body, full, s)) {
            s.insert(head);
            changed = true;
          }
          return true;
        });
      }
    }
  }
  return s;
}

LiftedModel::State LiftedModel::initial_state() const {
  State s;
  for (const auto& a : p_.init) s.insert(a.str());
  return with_derived(std::move(s));
}

std::string LiftedModel::why_not_applicable(const PlanStep& step, const State& s) const {
  const pddl::ActionSchema* a = d_.find_action(step.action);
  if (!a) return "unknown action '" + step.action + "'";
  if (a->params.size() != step.args.size())
    return "'" + step.action + "' takes " + std::to_string(a->params.size()) + " argument(s)";
  Binding b;
  for (std::size_t k = 0; k < step.args.size(); ++k) {
    const pddl::TypedName* o = p_.find_object(step.args[k]);
    if (!o) return "unknown object '" + step.args[k] + "'";
    if (!d_.is_subtype(o->type, a->params[k].type)) return "'" + step.args[k] + "' is not of type '" + a->params[k].type + "'";
    b[a->params[k].name] = step.args[k];
  }
  // a conjunction names its first false part, which is what a reader looks for
  const std::vector<Condition> whole{a->precondition};
  const auto& parts = a->precondition.kind == Kind::And ? a->precondition.parts : whole;
  for (const auto& part : parts)
    if (!holds(d_, p_, part, b, s)) return "precondition " + ground_text(part, b) + " does not hold";
  return {};
}

LiftedModel::State LiftedModel::apply(const PlanStep& step, const State& s) const {
  const pddl::ActionSchema* a = d_.find_action(step.action);
  Binding b;
  for (std::size_t k = 0; k < step.args.size(); ++k) b[a->params[k].name] = step.args[k];
  std::vector<std::string> adds, dels;
  for (const auto& e : a->effects) {
    (void)for_each_binding(d_, p_, e.vars, 0, b, [&](Binding& inner) {
      if (holds(d_, p_, e.condition, inner, s))  // decided in the state before the step
        (e.literal.negated ? dels : adds).push_back(ground_atom(e.literal.atom, inner));
      return true;
    });
  }
  State next = s;
  for (const auto& f : dels) next.erase(f);
  for (const auto& f : adds) next.insert(f);  // an atom both deleted and added stays true
  return with_derived(std::move(next));
}

std::int64_t LiftedModel::cost(const PlanStep& step) const {
  if (!p_.minimize_total_cost) return 1;
  const pddl::ActionSchema* a = d_.find_action(step.action);
  Binding b;
  for (std::size_t k = 0; k < step.args.size(); ++k) b[a->params[k].name] = step.args[k];
  std::int64_t total = 0;
  for (const auto& term : a->cost) {
    if (term.number) {
      total += *term.number;
      continue;
    }
    const std::string name = ground_atom(term.function, b);
    const auto it = p_.function_values.find(name);
    if (it == p_.function_values.end())
      throw pddl::PddlError(term.where, "the cost of " + step.str() + " needs " + name + ", which :init does not give");
    total += it->second;
  }
  return total;
}

bool LiftedModel::goal_holds(const State& s) const {
  Binding b;
  return holds(d_, p_, p_.goal, b, s);
}

std::vector<PlanStep> LiftedModel::all_steps() const {
  std::vector<PlanStep> out;
  for (const auto& a : d_.actions) {
    Binding b;
    (void)for_each_binding(d_, p_, a.params, 0, b, [&](Binding& full) {
      PlanStep step{a.name, {}};
      for (const auto& prm : a.params) step.args.push_back(full.at(prm.name));
      out.push_back(std::move(step));
      return true;
    });
  }
  return out;
}

ValidationResult validate_plan(const pddl::Domain& d, const pddl::Problem& p, const std::vector<PlanStep>& plan) {
  const LiftedModel model(d, p);
  LiftedModel::State state = model.initial_state();
  std::int64_t cost = 0;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const PlanStep& step = plan[i];
    const std::string why = model.why_not_applicable(step, state);
    if (!why.empty()) {
      const bool precondition = why.rfind("precondition", 0) == 0;
      return {false, static_cast<int>(i),
              "step " + std::to_string(i + 1) + (precondition ? " " + step.str() : std::string()) + ": " + why, cost};
    }
    cost += model.cost(step);
    state = model.apply(step, state);
  }
  if (!model.goal_holds(state)) {
    Binding b;
    const std::vector<Condition> whole{p.goal};
    const auto& parts = p.goal.kind == Kind::And ? p.goal.parts : whole;
    for (const auto& part : parts)
      if (!holds(d, p, part, b, state)) return {false, -1, "goal " + ground_text(part, b) + " does not hold after the plan", cost};
    return {false, -1, "goal does not hold after the plan", cost};
  }
  return {true, -1, "plan valid", cost};
}

std::vector<PlanStep> parse_plan(const std::string& text, const std::string& file) {
  const auto tokens = pddl::tokenize(text, file);
  std::vector<PlanStep> plan;
  std::size_t i = 0;
  auto loc = [&](const pddl::Token& t) { return pddl::SourceLocation{file, t.line, t.column}; };
  while (tokens[i].kind != pddl::Token::Kind::End) {
    if (tokens[i].kind != pddl::Token::Kind::LParen) throw pddl::PddlError(loc(tokens[i]), "expected '(' to open a plan step");
    ++i;
    if (tokens[i].kind != pddl::Token::Kind::Symbol) throw pddl::PddlError(loc(tokens[i]), "expected an action name");
    PlanStep s{tokens[i].text, {}};
    ++i;
    while (tokens[i].kind == pddl::Token::Kind::Symbol) s.args.push_back(tokens[i++].text);
    if (tokens[i].kind != pddl::Token::Kind::RParen) throw pddl::PddlError(loc(tokens[i]), "expected ')' to close the plan step");
    ++i;
    plan.push_back(std::move(s));
  }
  return plan;
}

std::string format_plan(const std::vector<PlanStep>& plan, std::int64_t cost, bool unit_cost) {
  std::ostringstream out;
  for (const auto& s : plan) out << s.str() << "\n";
  out << "; cost = " << cost << (unit_cost ? " (unit cost)\n" : " (general cost)\n");
  return out.str();
}

std::string format_plan(const std::vector<PlanStep>& plan) {
  return format_plan(plan, static_cast<std::int64_t>(plan.size()), true);
}

}  // namespace octamp::planning
