#include "core/pddl/parser.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "core/pddl/formula_reader.hpp"
#include "core/pddl/lexer.hpp"
#include "core/pddl/reader.hpp"
#include "core/pddl/requirements.hpp"

namespace octamp::pddl {

namespace detail {

namespace {

/// (:types ...): each type's parents. Parents never declared become subtypes of object; a
/// type that derives from itself is an error.
void parse_types(Cursor& c, Domain& d) {
  const auto types = parse_typed_list(c, false, ":types", /*either_allowed=*/false);
  for (const auto& t : types) {
    if (t.name == "object") continue;
    // A type named in several groups keeps every parent it was given (Fast Downward merges
    // them the same way; the storage domain of the IPC declares 'area' twice).
    auto& parents = d.type_parents[t.name];
    if (std::find(parents.begin(), parents.end(), t.type) == parents.end()) parents.push_back(t.type);
  }
  // Parents named but never declared are implicit subtypes of object, as PDDL allows.
  std::vector<std::string> implicit;
  for (const auto& [name, parents] : d.type_parents)
    for (const auto& p : parents)
      if (p != "object" && !d.type_parents.count(p)) implicit.push_back(p);
  for (const auto& p : implicit) d.type_parents[p] = {"object"};
  // A cycle makes a type its own ancestor: depth-first from each type over its parents.
  for (const auto& entry : d.type_parents) {
    const std::string& name = entry.first;  // a plain name: clang 14 cannot capture a structured binding
    std::vector<std::string> todo(entry.second.begin(), entry.second.end());
    std::set<std::string> seen;
    while (!todo.empty()) {
      const std::string t = todo.back();
      todo.pop_back();
      if (t == name) {
        const auto it = std::find_if(types.begin(), types.end(), [&](const TypedName& n) { return n.name == name; });
        throw PddlError(it != types.end() ? it->where : c.here(), "type '" + name + "' derives from itself");
      }
      if (t == "object" || !seen.insert(t).second) continue;
      const auto& ps = d.type_parents.at(t);
      todo.insert(todo.end(), ps.begin(), ps.end());
    }
  }
}

/// (:action name ...): the keyword was read, the closing paren is consumed.
ActionSchema parse_action(Cursor& c, const Domain& d, const std::map<std::string, std::string>& constants,
                          const SourceLocation& where, RequirementUse& requirements) {
  ActionSchema a;
  const Token& name = c.expect_symbol("an action name");
  if (is_keyword(name.text) || is_variable(name.text)) c.fail(name, "an action name");
  a.name = name.text;
  a.where = where;
  Scope scope{{}, &constants};
  FormulaReader read(c, d, scope, requirements);
  bool seen_params = false, seen_pre = false, seen_eff = false;
  while (!c.at_rparen()) {
    const Token& kw = c.expect_symbol(":parameters, :precondition or :effect");
    if (kw.text == ":parameters") {
      if (seen_params) throw PddlError(c.at(kw), "duplicate :parameters in action '" + a.name + "'");
      if (seen_pre || seen_eff) throw PddlError(c.at(kw), ":parameters must come first in action '" + a.name + "'");
      seen_params = true;
      c.expect_lparen(":parameters");
      a.params = parse_typed_list(c, true, ":parameters of '" + a.name + "'");
      c.expect_rparen(":parameters");
      check_typing_used(requirements, a.params);
      for (const auto& p : a.params) {
        check_type_known(d, p);
        for (const auto& [prev, type] : scope.vars)
          if (prev == p.name)
            throw PddlError(p.where, "duplicate parameter '" + p.name + "' in action '" + a.name + "'");
        scope.vars.emplace_back(p.name, p.type);
      }
    } else if (kw.text == ":precondition") {
      if (seen_pre) throw PddlError(c.at(kw), "duplicate :precondition in action '" + a.name + "'");
      seen_pre = true;
      a.precondition = read.condition("the precondition of '" + a.name + "'");
    } else if (kw.text == ":effect") {
      if (seen_eff) throw PddlError(c.at(kw), "duplicate :effect in action '" + a.name + "'");
      seen_eff = true;
      read.effect("the effect of '" + a.name + "'", a.effects, a.cost);
    } else {
      c.fail(kw, ":parameters, :precondition or :effect in action '" + a.name + "'");
    }
  }
  c.expect_rparen("the action '" + a.name + "'");
  return a;
}

/// (:derived (pred ?x - t ...) body): the keyword was read, the closing paren is consumed.
Axiom parse_axiom(Cursor& c, const Domain& d, const std::map<std::string, std::string>& constants,
                  const SourceLocation& where, RequirementUse& requirements) {
  requirements.need(":derived-predicates", where, [] { return std::string("(:derived ...) used"); });
  Axiom ax;
  ax.where = where;
  c.expect_lparen("the head of a derived predicate");
  const Token& pn = c.expect_symbol("a predicate name");
  const PredicateDecl* decl = d.find_predicate(pn.text);
  if (!decl) throw PddlError(c.at(pn), "unknown predicate '" + pn.text + "' in (:derived ...)");
  ax.params = parse_typed_list(c, true, "the head of '" + pn.text + "'");
  c.expect_rparen("the head of a derived predicate");
  if (ax.params.size() != decl->params.size())
    throw PddlError(c.at(pn), "predicate '" + pn.text + "' takes " + std::to_string(decl->params.size()) +
                                  " argument(s), " + std::to_string(ax.params.size()) + " given");
  Scope scope{{}, &constants};
  for (std::size_t k = 0; k < ax.params.size(); ++k) {
    auto& prm = ax.params[k];
    if (prm.type == "object") prm.type = decl->params[k].type;  // untyped head: the declaration's types
    check_type_known(d, prm);
    for (const auto& [prev, type] : scope.vars)
      if (prev == prm.name) throw PddlError(prm.where, "duplicate variable '" + prm.name + "' in a derived predicate's head");
    scope.vars.emplace_back(prm.name, prm.type);
  }
  ax.head = Atom{pn.text, {}, c.at(pn)};
  for (const auto& prm : ax.params) ax.head.args.push_back(prm.name);
  FormulaReader read(c, d, scope, requirements);
  ax.body = read.condition("the rule of derived predicate '" + pn.text + "'");
  c.expect_rparen("(:derived ...)");
  return ax;
}

/// (:functions ...): the cost functions, untyped or of type number.
void parse_functions(Cursor& c, Domain& d, const SourceLocation& at, RequirementUse& requirements) {
  // the functions octamp reads are action costs' (numeric fluents are refused where used)
  requirements.need(":action-costs", at, [] { return std::string("(:functions ...) used"); });
  // "(f ?a) - number": the type only says what PDDL 2.1 leaves implicit, so it is checked and dropped
  while (!c.at_rparen()) {
    if (c.at_symbol("-")) {
      c.next();
      const Token& ty = c.expect_symbol("'number' after '-' in :functions");
      if (ty.text != "number")
        throw PddlError(c.at(ty), "function type '" + ty.text +
                                      "' is not supported (object fluents; octamp reads numeric cost functions)");
      continue;
    }
    c.expect_lparen("a function declaration");
    const Token& fn = c.expect_symbol("a function name");
    if (is_variable(fn.text) || is_keyword(fn.text)) c.fail(fn, "a function name");
    PredicateDecl f{fn.text, parse_typed_list(c, true, "the parameters of '" + fn.text + "'"), c.at(fn)};
    c.expect_rparen("the function declaration");
    if (d.find_function(f.name) || d.find_predicate(f.name))
      throw PddlError(f.where, "duplicate function '" + f.name + "'");
    check_typing_used(requirements, f.params);
    for (const auto& prm : f.params) check_type_known(d, prm);
    d.functions.push_back(std::move(f));
  }
}

/// The body of parse_domain, reading into `d` (keeping_warnings keeps its warnings on an error).
void read_domain(Cursor& c, const std::string& file, Domain& d) {
  d.file = file;
  const SourceLocation opened = c.here();
  c.expect_lparen("the domain definition");
  c.expect_keyword("define");
  c.expect_lparen("the domain name");
  c.expect_keyword("domain");
  d.name = c.expect_symbol("a domain name").text;
  c.expect_rparen("the domain name");

  std::set<std::string> seen_sections;
  std::map<std::string, std::string> constants;  // name -> type, for checking action bodies
  RequirementUse requirements(d.warnings);
  while (!c.at_rparen()) {
    if (c.peek().kind == Token::Kind::End) unclosed(c, "domain", opened);
    c.expect_lparen("a domain section such as (:predicates ...)");
    const Token& kw = c.expect_symbol("a section keyword such as :predicates");
    const SourceLocation kw_at = c.at(kw);
    const std::string section = kw.text;
    if (section != ":action" && !seen_sections.insert(section).second)
      throw PddlError(kw_at, "duplicate section '" + section + "'");
    if (section == ":requirements") {
      d.requirements = parse_requirements(c);
      requirements.declare(d.requirements);
    } else if (section == ":types") {
      requirements.need(":typing", kw_at, [] { return std::string("(:types ...) used"); });
      parse_types(c, d);
    } else if (section == ":constants") {
      auto ks = parse_typed_list(c, false, ":constants");
      check_typing_used(requirements, ks);
      for (auto& k : ks) {
        check_type_known(d, k);
        if (!constants.emplace(k.name, k.type).second) throw PddlError(k.where, "duplicate constant '" + k.name + "'");
        d.constants.push_back(std::move(k));
      }
    } else if (section == ":predicates") {
      while (!c.at_rparen()) {
        c.expect_lparen("a predicate declaration");
        const Token& pn = c.expect_symbol("a predicate name");
        if (is_variable(pn.text) || is_keyword(pn.text)) c.fail(pn, "a predicate name");
        PredicateDecl p{pn.text, parse_typed_list(c, true, "the parameters of '" + pn.text + "'"), c.at(pn)};
        c.expect_rparen("the predicate declaration");
        if (d.find_predicate(p.name)) throw PddlError(p.where, "duplicate predicate '" + p.name + "'");
        check_typing_used(requirements, p.params);
        for (const auto& prm : p.params) check_type_known(d, prm);
        d.predicates.push_back(std::move(p));
      }
    } else if (section == ":functions") {
      parse_functions(c, d, kw_at, requirements);
    } else if (section == ":action") {
      auto a = parse_action(c, d, constants, kw_at, requirements);
      if (d.find_action(a.name)) throw PddlError(kw_at, "duplicate action '" + a.name + "'");
      d.actions.push_back(std::move(a));
      continue;  // parse_action consumed the closing paren
    } else if (section == ":derived") {
      d.axioms.push_back(parse_axiom(c, d, constants, kw_at, requirements));
      seen_sections.erase(section);  // one (:derived ...) per rule
      continue;
    } else if (section == ":durative-action") {
      throw PddlError(kw_at, "durative actions (requirement :durative-actions) are not supported");
    } else {
      c.fail(kw, "a domain section (:requirements, :types, :constants, :predicates, :functions, :action, :derived)");
    }
    c.expect_rparen("the section '" + section + "'");
  }
  c.expect_rparen("the domain definition");
  if (c.peek().kind != Token::Kind::End) c.fail(c.peek(), "end of file after the domain definition");
  // Derived predicates are defined by their rules only: no action may change them.
  for (const auto& a : d.actions)
    for (const auto& e : a.effects)
      if (d.is_derived(e.literal.atom.predicate))
        throw PddlError(e.literal.atom.where, "derived predicate '" + e.literal.atom.predicate +
                                                  "' cannot be an effect (of action '" + a.name + "')");
}

}  // namespace

}  // namespace detail

Domain parse_domain(std::string_view text, const std::string& file) {
  detail::Cursor c(tokenize(text, file), file);
  Domain d;
  return detail::keeping_warnings(d, [&] { detail::read_domain(c, file, d); });
}

Domain load_domain(const std::string& path) { return parse_domain(read_text_file(path), path); }

}  // namespace octamp::pddl
