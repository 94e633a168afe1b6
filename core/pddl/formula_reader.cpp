#include "core/pddl/formula_reader.hpp"

namespace octamp::pddl::detail {

namespace {

/// True when `h` may open a connective, quantifier, numeric form or effect keyword rather
/// than an atom; a switch on the first letter spares most atoms every comparison.
bool may_be_keyword(const std::string& h) {
  switch (h.empty() ? '\0' : h[0]) {
    case 'a': return h == "and" || h == "assign";
    case 'o': return h == "or";
    case 'n': return h == "not";
    case 'i': return h == "imply" || h == "increase";
    case 'e': return h == "exists";
    case 'f': return h == "forall";
    case 'w': return h == "when";
    case 'd': return h == "decrease";
    case 's': return h == "scale-up" || h == "scale-down";
    case '<':
    case '>':
    case '=': return true;
    default: return false;
  }
}

}  // namespace

void Checker::check_atom(const Atom& a, const Scope& scope, const std::string& where) const {
  if (a.is_equality()) {
    requirements_.need(":equality", a.where, [&] { return "'=' used in " + where; });
    if (a.args.size() != 2)
      throw PddlError(a.where, "'=' takes 2 arguments, " + std::to_string(a.args.size()) + " given");
    for (const auto& arg : a.args) (void)check_arg(a, arg, scope);
    return;
  }
  const PredicateDecl* p = d_.find_predicate(a.predicate);
  if (!p) {
    if (d_.find_function(a.predicate))
      throw PddlError(a.where, "'" + a.predicate + "' is a function, not a predicate, in " + where +
                                   " (numeric conditions are not supported: octamp reads :action-costs only)");
    throw PddlError(a.where, "unknown predicate '" + a.predicate + "' in " + where);
  }
  check_arguments(a, *p, "predicate", scope);
}

void Checker::check_function_term(const Atom& a, const Scope& scope) const {
  const PredicateDecl* f = d_.find_function(a.predicate);
  if (!f) throw PddlError(a.where, "unknown function '" + a.predicate + "'");
  check_arguments(a, *f, "function", scope);
}

void Checker::check_arguments(const Atom& a, const PredicateDecl& p, const char* kind, const Scope& scope) const {
  if (p.params.size() != a.args.size()) {
    throw PddlError(a.where, std::string(kind) + " '" + a.predicate + "' takes " + std::to_string(p.params.size()) +
                                 " argument(s), " + std::to_string(a.args.size()) + " given");
  }
  for (std::size_t k = 0; k < a.args.size(); ++k) {
    const std::string t = check_arg(a, a.args[k], scope);
    const std::string& want = p.params[k].type;
    // Accept either direction of subtyping for variables (the grounder filters by the object);
    // for objects the type must fit the predicate's parameter.
    const bool ok = d_.is_subtype(t, want) || (is_variable(a.args[k]) && d_.is_subtype(want, t));
    if (!ok) {
      throw PddlError(a.where, "argument " + std::to_string(k + 1) + " of '" + a.predicate + "' is '" + a.args[k] +
                                   "' of type '" + t + "', expected type '" + want + "'");
    }
  }
}

std::string Checker::check_arg(const Atom& a, const std::string& arg, const Scope& scope) const {
  const std::string* t = scope.type_of(arg);
  if (!t) {
    if (is_variable(arg)) throw PddlError(a.where, scope.unbound_prefix + " '" + arg + "'" + scope.unbound_suffix);
    throw PddlError(a.where, "unknown object '" + arg + "'");
  }
  return *t;
}

void check_type_known(const Domain& d, const TypedName& n) {
  if (n.type.front() != '(') {
    if (n.type != "object" && !d.type_parents.count(n.type))
      throw PddlError(n.where, "unknown type '" + n.type + "' of '" + n.name + "'");
    return;
  }
  for (const auto& t : either_members(n.type))
    if (t != "object" && !d.type_parents.count(t))
      throw PddlError(n.where, "unknown type '" + t + "' of '" + n.name + "'");
}

Condition FormulaReader::condition(const std::string& what) {
  if (c_.peek().kind == Token::Kind::LParen && c_.peek(1).kind == Token::Kind::RParen) {
    Condition empty;
    empty.where = c_.here();
    c_.next();
    c_.next();
    return empty;
  }
  if (c_.peek().kind != Token::Kind::LParen || c_.peek(1).kind != Token::Kind::Symbol) {
    Atom a = parse_atom(c_, what);  // fails with the located "expected" message
    return Condition::of_atom(std::move(a));
  }
  if (!may_be_keyword(c_.peek(1).text)) {
    Atom a = parse_atom(c_, what);
    check_.check_atom(a, scope_, what);
    return Condition::of_atom(std::move(a));
  }
  const Token& head = c_.peek(1);
  const SourceLocation at = c_.at(head);
  const std::string& h = head.text;
  Condition out;
  out.where = at;
  if (h == "and" || h == "or") {
    if (h == "or") need(":disjunctive-preconditions", "'or'", at, what);
    out.kind = h == "and" ? Condition::Kind::And : Condition::Kind::Or;
    c_.next();
    c_.next();
    while (!c_.at_rparen()) {
      if (c_.peek().kind != Token::Kind::LParen) c_.fail(c_.peek(), "a condition or ')' in " + what);
      out.parts.push_back(condition(what));
    }
    c_.expect_rparen("'" + h + "'");
    return out;
  }
  if (h == "not") {
    c_.next();
    c_.next();
    out.kind = Condition::Kind::Not;
    out.parts.push_back(condition(what));
    c_.expect_rparen("'not'");
    const Condition& inner = out.parts.front();
    const bool equality = inner.kind == Condition::Kind::Atom && inner.atom.is_equality();
    // :disjunctive-preconditions allows negated formulas, hence negated atoms, too
    if (!equality && !requirements_.declares(":disjunctive-preconditions"))
      requirements_.need(":negative-preconditions", inner.where, [&] { return "a negative condition used in " + what; });
    return out;
  }
  if (h == "imply") {
    need(":disjunctive-preconditions", "'imply'", at, what);
    c_.next();
    c_.next();
    out.kind = Condition::Kind::Imply;
    out.parts.push_back(condition(what));
    out.parts.push_back(condition(what));
    c_.expect_rparen("'imply'");
    return out;
  }
  if (h == "exists" || h == "forall") {
    const bool exists = h == "exists";
    need(exists ? ":existential-preconditions" : ":universal-preconditions", exists ? "'exists'" : "'forall'", at, what);
    c_.next();
    c_.next();
    out.kind = h == "exists" ? Condition::Kind::Exists : Condition::Kind::Forall;
    out.vars = quantified_variables("'" + h + "' in " + what);
    const std::size_t depth = scope_.vars.size();
    for (const auto& v : out.vars) scope_.vars.emplace_back(v.name, v.type);
    out.parts.push_back(condition(what));
    scope_.vars.resize(depth);
    c_.expect_rparen("'" + h + "'");
    return out;
  }
  if (h == "<" || h == ">" || h == "<=" || h == ">=") {
    throw PddlError(at, "numeric comparison '" + h + "' in " + what +
                            " is not supported (requirement :numeric-fluents; octamp reads :action-costs only)");
  }
  if (h == "=" && c_.peek(2).kind == Token::Kind::LParen) {
    throw PddlError(at, "numeric comparison '=' of function terms in " + what +
                            " is not supported (requirement :numeric-fluents; octamp reads :action-costs only)");
  }
  if (h == "when" || h == "increase") c_.fail(head, "a condition in " + what);
  Atom a = parse_atom(c_, what);
  check_.check_atom(a, scope_, what);
  return Condition::of_atom(std::move(a));
}

void FormulaReader::effect(const std::string& what, std::vector<Effect>& out, std::vector<CostTerm>& cost) {
  effect_into(what, {}, Condition{}, out, cost);
}

void FormulaReader::need(std::string_view requirement, std::string_view what_used, const SourceLocation& at,
                         const std::string& where) {
  requirements_.need(requirement, at, [&] { return std::string(what_used) + " used in " + where; });
}

std::vector<TypedName> FormulaReader::quantified_variables(const std::string& what) {
  c_.expect_lparen("the variables of " + what);
  auto vars = parse_typed_list(c_, true, "the variables of " + what);
  c_.expect_rparen("the variables of " + what);
  check_typing_used(requirements_, vars);
  for (const auto& v : vars) check_type_known(d_, v);
  return vars;
}

void FormulaReader::effect_into(const std::string& what, const std::vector<TypedName>& vars, const Condition& when,
                                std::vector<Effect>& out, std::vector<CostTerm>& cost) {
  if (c_.peek().kind == Token::Kind::LParen && c_.peek(1).kind == Token::Kind::RParen) {
    c_.next();
    c_.next();
    return;
  }
  if (c_.peek().kind == Token::Kind::LParen && c_.peek(1).kind == Token::Kind::Symbol &&
      may_be_keyword(c_.peek(1).text)) {
    const Token& head = c_.peek(1);
    const SourceLocation at = c_.at(head);
    const std::string& h = head.text;
    if (h == "and") {
      c_.next();
      c_.next();
      while (!c_.at_rparen()) {
        if (c_.peek().kind != Token::Kind::LParen) c_.fail(c_.peek(), "an effect or ')' in " + what);
        effect_into(what, vars, when, out, cost);
      }
      c_.expect_rparen("'and'");
      return;
    }
    if (h == "forall") {
      need(":conditional-effects", "'forall'", at, what);  // "used in the effect of" says where
      c_.next();
      c_.next();
      std::vector<TypedName> inner = vars;
      const auto more = quantified_variables("'forall' in " + what);
      inner.insert(inner.end(), more.begin(), more.end());
      const std::size_t depth = scope_.vars.size();
      for (const auto& v : more) scope_.vars.emplace_back(v.name, v.type);
      effect_into(what, inner, when, out, cost);
      scope_.vars.resize(depth);
      c_.expect_rparen("'forall'");
      return;
    }
    if (h == "when") {
      need(":conditional-effects", "'when'", at, what);
      c_.next();
      c_.next();
      Condition cond = condition("the condition of a 'when' in " + what);
      Condition both = when;
      if (both.is_empty()) {
        both = std::move(cond);
      } else {
        Condition conj;
        conj.where = at;
        conj.parts = {both, std::move(cond)};
        both = std::move(conj);
      }
      effect_into(what, vars, both, out, cost);
      c_.expect_rparen("'when'");
      return;
    }
    if (h == "increase") {
      cost.push_back(cost_increase(what, vars, when, at));
      return;
    }
    if (h == "decrease" || h == "assign" || h == "scale-up" || h == "scale-down") {
      throw PddlError(at, "numeric effect '" + h + "' in " + what +
                              " is not supported (requirement :numeric-fluents; octamp reads :action-costs: "
                              "(increase (total-cost) ...))");
    }
    if (h == "not") {
      c_.next();
      c_.next();
      Atom a = parse_atom(c_, what);
      c_.expect_rparen("'not'");
      literal_effect(std::move(a), true, vars, when, what, out);
      return;
    }
  }
  literal_effect(parse_atom(c_, what), false, vars, when, what, out);
}

void FormulaReader::literal_effect(Atom a, bool negated, const std::vector<TypedName>& vars,
                                   const Condition& when, const std::string& what, std::vector<Effect>& out) const {
  if (a.is_equality()) throw PddlError(a.where, "'=' cannot be an effect");
  check_.check_atom(a, scope_, what);
  Effect e;
  if (!vars.empty()) e.vars = vars;  // copied only when there is something to copy
  if (!when.is_empty()) e.condition = when;
  e.literal = {std::move(a), negated};
  out.push_back(std::move(e));
}

CostTerm FormulaReader::cost_increase(const std::string& what, const std::vector<TypedName>& vars,
                                      const Condition& when, const SourceLocation& at) {
  c_.next();
  c_.next();
  requirements_.need(":action-costs", at, [&] { return "'increase' used in " + what; });
  Atom target = parse_atom(c_, what);
  if (target.predicate != "total-cost" || !target.args.empty()) {
    throw PddlError(target.where, "'increase' of '" + target.predicate + "' in " + what +
                                      " is not supported (numeric fluents, requirement :numeric-fluents; octamp "
                                      "reads :action-costs: only (total-cost) may be increased)");
  }
  if (!vars.empty() || !when.is_empty())
    throw PddlError(at, "a cost inside 'forall' or 'when' in " + what + " is not supported (conditional costs)");
  CostTerm term;
  term.where = c_.here();
  if (c_.peek().kind == Token::Kind::Symbol) {
    const Token& n = c_.next();
    term.number = parse_cost_number(n.text);
    if (!term.number)
      throw PddlError(c_.at(n), "an action cost must be a non-negative integer, found '" + n.text + "'");
  } else {
    term.function = parse_atom(c_, "the cost of " + what);
    if (term.function.predicate == "total-cost")
      throw PddlError(term.function.where, "(total-cost) cannot be its own increase");
    check_.check_function_term(term.function, scope_);
  }
  c_.expect_rparen("'increase'");
  return term;
}

}  // namespace octamp::pddl::detail
