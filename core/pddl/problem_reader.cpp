#include "core/pddl/parser.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <unordered_set>

#include "core/pddl/formula_reader.hpp"
#include "core/pddl/lexer.hpp"
#include "core/pddl/reader.hpp"
#include "core/pddl/requirements.hpp"

namespace octamp::pddl {

namespace detail {

namespace {

/// Whether `s` starts as a number does (the time of a timed initial literal).
bool looks_numeric(const std::string& s) {
  return !s.empty() && (std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '-' || s[0] == '.');
}

/// The body of parse_problem, reading into `p` (keeping_warnings keeps its warnings on an error).
void read_problem(Cursor& c, const std::string& file, const Domain& d, Problem& p) {
  p.file = file;
  const SourceLocation opened = c.here();
  c.expect_lparen("the problem definition");
  c.expect_keyword("define");
  c.expect_lparen("the problem name");
  c.expect_keyword("problem");
  p.name = c.expect_symbol("a problem name").text;
  c.expect_rparen("the problem name");

  std::set<std::string> seen_sections;
  std::unordered_set<std::string> init_seen;
  bool have_goal = false;
  std::map<std::string, std::string> types;
  for (const auto& k : d.constants) types.emplace(k.name, k.type);
  Scope scope{{}, &types};
  // The problem may use what its domain or itself declares (Fast Downward joins the two lists).
  RequirementUse requirements(p.warnings);
  requirements.declare(d.requirements);
  for (const auto& w : d.warnings) requirements.already_reported(w.requirement);
  Checker check(d, requirements);
  while (!c.at_rparen()) {
    if (c.peek().kind == Token::Kind::End) unclosed(c, "problem", opened);
    c.expect_lparen("a problem section such as (:init ...)");
    const Token& kw = c.expect_symbol("a section keyword such as :init");
    const SourceLocation kw_at = c.at(kw);
    const std::string section = kw.text;
    if (!seen_sections.insert(section).second) throw PddlError(kw_at, "duplicate section '" + section + "'");
    if (section == ":domain") {
      const Token& dn = c.expect_symbol("a domain name");
      if (dn.text != d.name)
        throw PddlError(c.at(dn), "problem is for domain '" + dn.text + "' but the domain is '" + d.name + "'");
      p.domain_name = dn.text;
    } else if (section == ":requirements") {
      requirements.declare(parse_requirements(c));
    } else if (section == ":objects") {
      auto objs = parse_typed_list(c, false, ":objects");
      check_typing_used(requirements, objs);
      for (auto& o : objs) {
        check_type_known(d, o);
        const auto known = types.find(o.name);
        if (known != types.end()) {
          const bool constant = std::any_of(d.constants.begin(), d.constants.end(),
                                            [&](const TypedName& k) { return k.name == o.name; });
          // A problem may list a domain constant again (IPC problems do); it stays one object.
          if (constant && known->second == o.type) continue;
          throw PddlError(o.where, "duplicate object '" + o.name + "'" +
                                       (constant ? " (already a constant of domain '" + d.name + "' of type '" +
                                                       known->second + "', here of type '" + o.type + "')"
                                                 : ""));
        }
        types.emplace(o.name, o.type);
        p.objects.push_back(std::move(o));
      }
    } else if (section == ":init") {
      while (!c.at_rparen()) {
        if (c.at_form("not"))
          throw PddlError(c.at(c.peek(1)), "negative literal in :init (the initial state lists true atoms only)");
        if (c.at_form("at") && c.peek(2).kind == Token::Kind::Symbol && looks_numeric(c.peek(2).text))
          throw PddlError(c.at(c.peek(1)), "timed initial literals (requirement :timed-initial-literals) are not supported");
        if (c.at_form("=") && c.peek(2).kind == Token::Kind::LParen) {
          // (= (f a b) 5): the value of a cost function
          c.next();
          c.next();
          Atom term = parse_atom(c, ":init");
          check.check_function_term(term, scope);
          const Token& v = c.expect_symbol("a number after the function term in :init");
          const auto value = parse_cost_number(v.text);
          if (!value)
            throw PddlError(c.at(v), "the value of " + term.str() +
                                         " must be a non-negative integer (action costs), found '" + v.text + "'");
          c.expect_rparen("'='");
          if (!p.function_values.emplace(term.str(), *value).second)
            throw PddlError(term.where, "duplicate value of " + term.str() + " in :init");
          continue;
        }
        Atom a = parse_atom(c, ":init");
        if (a.is_equality()) throw PddlError(a.where, "'=' cannot appear in :init");
        for (const auto& arg : a.args)
          if (is_variable(arg)) throw PddlError(a.where, "variable '" + arg + "' in :init");
        check.check_atom(a, scope, ":init");
        if (d.is_derived(a.predicate))
          throw PddlError(a.where, "derived predicate '" + a.predicate + "' in :init (its rules decide it)");
        // duplicates are legal and dropped; a set keeps this linear for large initial states
        if (init_seen.insert(a.str()).second) p.init.push_back(std::move(a));
      }
    } else if (section == ":goal") {
      have_goal = true;
      Scope goal_scope{{}, &types, "variable", " in :goal is not bound by exists or forall"};
      FormulaReader read(c, d, goal_scope, requirements);
      p.goal = read.condition(":goal");
    } else if (section == ":metric") {
      const Token& dir = c.expect_symbol("'minimize' in :metric");
      if (dir.text != "minimize")
        throw PddlError(c.at(dir), "metric '" + dir.text + "' is not supported (octamp minimises (total-cost))");
      const SourceLocation term_at = c.here();
      if (c.peek().kind != Token::Kind::LParen) c.fail(c.peek(), "(total-cost) after 'minimize'");
      const Atom term = parse_atom(c, ":metric");
      if (term.predicate != "total-cost" || !term.args.empty())
        throw PddlError(term_at, "metric " + term.str() + " is not supported (octamp minimises (total-cost))");
      if (!d.find_function("total-cost"))
        throw PddlError(term_at, "(:metric minimize (total-cost)) but the domain declares no (total-cost) function");
      p.minimize_total_cost = true;
    } else {
      c.fail(kw, "a problem section (:domain, :requirements, :objects, :init, :goal, :metric)");
    }
    c.expect_rparen("the section '" + section + "'");
  }
  c.expect_rparen("the problem definition");
  if (c.peek().kind != Token::Kind::End) c.fail(c.peek(), "end of file after the problem definition");
  if (p.domain_name.empty()) throw PddlError({file, 1, 1}, "problem has no (:domain ...) section");
  if (!have_goal) throw PddlError({file, 1, 1}, "problem has no (:goal ...) section");
  for (const auto& k : d.constants) p.objects.push_back(k);
}

}  // namespace

}  // namespace detail

Problem parse_problem(std::string_view text, const std::string& file, const Domain& d) {
  detail::Cursor c(tokenize(text, file), file);
  Problem p;
  return detail::keeping_warnings(p, [&] { detail::read_problem(c, file, d, p); });
}

Problem load_problem(const std::string& path, const Domain& domain) {
  return parse_problem(read_text_file(path), path, domain);
}

}  // namespace octamp::pddl
