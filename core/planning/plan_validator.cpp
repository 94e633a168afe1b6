#include "core/planning/plan_validator.hpp"

#include <algorithm>
#include <set>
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

std::string ground_atom(const pddl::Atom& a, const pddl::ActionSchema& s, const std::vector<std::string>& args) {
  std::string out = "(" + a.predicate;
  for (const auto& x : a.args) {
    std::string v = x;
    for (std::size_t k = 0; k < s.params.size(); ++k)
      if (s.params[k].name == x) v = args[k];
    out += " " + v;
  }
  return out + ")";
}

std::string atom_text(const pddl::Atom& a) { return a.str(); }

}  // namespace

ValidationResult validate_plan(const pddl::Domain& d, const pddl::Problem& p, const std::vector<PlanStep>& plan) {
  std::set<std::string> state;
  for (const auto& a : p.init) state.insert(atom_text(a));
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const PlanStep& step = plan[i];
    const int si = static_cast<int>(i);
    const pddl::ActionSchema* s = d.find_action(step.action);
    if (!s) return {false, si, "step " + std::to_string(i + 1) + ": unknown action '" + step.action + "'"};
    if (s->params.size() != step.args.size())
      return {false, si, "step " + std::to_string(i + 1) + ": '" + step.action + "' takes " +
                             std::to_string(s->params.size()) + " argument(s)"};
    for (std::size_t k = 0; k < step.args.size(); ++k) {
      const pddl::TypedName* o = p.find_object(step.args[k]);
      if (!o) return {false, si, "step " + std::to_string(i + 1) + ": unknown object '" + step.args[k] + "'"};
      if (!d.is_subtype(o->type, s->params[k].type))
        return {false, si, "step " + std::to_string(i + 1) + ": '" + step.args[k] + "' is not of type '" +
                               s->params[k].type + "'"};
    }
    for (const auto& l : s->precondition) {
      bool holds;
      if (l.atom.is_equality()) {
        const std::string a = ground_atom({"x", {l.atom.args[0]}, {}}, *s, step.args);
        const std::string b = ground_atom({"x", {l.atom.args[1]}, {}}, *s, step.args);
        holds = (a == b) != l.negated;
      } else {
        holds = state.count(ground_atom(l.atom, *s, step.args)) != static_cast<std::size_t>(l.negated);
      }
      if (!holds) {
        return {false, si, "step " + std::to_string(i + 1) + " " + step.str() + ": precondition " +
                               (l.negated ? "(not " + ground_atom(l.atom, *s, step.args) + ")"
                                          : ground_atom(l.atom, *s, step.args)) +
                               " does not hold"};
      }
    }
    for (const auto& e : s->del) state.erase(ground_atom(e, *s, step.args));
    for (const auto& e : s->add) state.insert(ground_atom(e, *s, step.args));
  }
  for (const auto& g : p.goal) {
    bool holds;
    if (g.atom.is_equality()) holds = (g.atom.args[0] == g.atom.args[1]) != g.negated;
    else holds = state.count(atom_text(g.atom)) != static_cast<std::size_t>(g.negated);
    if (!holds) return {false, -1, "goal " + g.str() + " does not hold after the plan"};
  }
  return {true, -1, "plan valid"};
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

std::string format_plan(const std::vector<PlanStep>& plan) {
  std::ostringstream out;
  for (const auto& s : plan) out << s.str() << "\n";
  out << "; cost = " << plan.size() << " (unit cost)\n";
  return out.str();
}

}  // namespace octamp::planning
