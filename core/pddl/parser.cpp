#include "core/pddl/parser.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <fstream>
#include <set>
#include <sstream>
#include <unordered_set>

#include "core/pddl/lexer.hpp"
#include "core/pddl/pddl_error.hpp"

namespace octamp::pddl {

namespace {

const std::set<std::string> kSupportedRequirements = {
    ":strips",        ":typing",          ":negative-preconditions", ":equality", ":disjunctive-preconditions",
    ":existential-preconditions", ":universal-preconditions", ":quantified-preconditions", ":conditional-effects",
    ":adl",           ":action-costs",    ":derived-predicates",    ":negation"};

/// Requirements that name a group of others (PDDL 1.2 / 2.1); :adl also allows negations,
/// which every ADL domain of the IPC uses.
const std::map<std::string, std::vector<std::string>> kImpliedRequirements = {
    {":adl",
     {":strips", ":typing", ":negative-preconditions", ":disjunctive-preconditions", ":equality",
      ":existential-preconditions", ":universal-preconditions", ":quantified-preconditions", ":conditional-effects"}},
    {":quantified-preconditions", {":existential-preconditions", ":universal-preconditions"}},
    // PDDL 1.2's name for negative conditions, which Fast Downward's translator also accepts
    // (IPC 1998 and 2000 domains declare it)
    {":negation", {":negative-preconditions"}},
};

/// Why a known but unsupported requirement is refused.
std::string unsupported_requirement_reason(const std::string& r) {
  if (r == ":numeric-fluents" || r == ":fluents" || r == ":object-fluents")
    return "numeric fluents other than action costs are not supported (octamp reads :action-costs: "
           "the total-cost fluent increased by numbers or static functions)";
  if (r == ":durative-actions" || r == ":duration-inequalities" || r == ":continuous-effects" ||
      r == ":timed-initial-literals")
    return "temporal planning is not supported";
  if (r == ":preferences" || r == ":constraints") return "preferences and state-trajectory constraints are not supported";
  return "unknown requirement";
}

/// Token cursor with the expectations that produce located messages.
class Cursor {
 public:
  Cursor(std::vector<Token> tokens, const std::string& file)
      : tokens_(std::move(tokens)), file_(std::make_shared<const std::string>(file)) {}

  [[nodiscard]] const Token& peek(std::size_t ahead = 0) const {
    return tokens_[std::min(pos_ + ahead, tokens_.size() - 1)];
  }
  const Token& next() {
    const Token& t = peek();
    if (pos_ < tokens_.size() - 1) ++pos_;
    return t;
  }
  [[nodiscard]] SourceLocation here() const { return at(peek()); }
  [[nodiscard]] SourceLocation at(const Token& t) const { return {file_, t.line, t.column}; }
  [[nodiscard]] const std::string& file() const { return *file_; }

  [[noreturn]] void fail(const Token& t, const std::string& expected) const {
    throw PddlError(at(t), "expected " + expected + ", found " + describe(t));
  }
  void expect_lparen(const char* what) { expect_lparen(std::string_view(what)); }
  void expect_lparen(std::string_view what) {
    if (peek().kind != Token::Kind::LParen) fail(peek(), "'(' to open " + std::string(what));
    next();
  }
  void expect_rparen(const char* what) { expect_rparen(std::string_view(what)); }
  void expect_rparen(std::string_view what) {
    if (peek().kind != Token::Kind::RParen) fail(peek(), "')' to close " + std::string(what));
    next();
  }
  /// `expected` + `context` is only assembled when the expectation fails.
  const Token& expect_symbol(const char* expected, const std::string& context = {}) {
    if (peek().kind != Token::Kind::Symbol) fail(peek(), expected + context);
    return next();
  }
  void expect_keyword(const std::string& kw) {
    if (peek().kind != Token::Kind::Symbol || peek().text != kw) fail(peek(), "'" + kw + "'");
    next();
  }
  [[nodiscard]] bool at_rparen() const { return peek().kind == Token::Kind::RParen; }
  [[nodiscard]] bool at_symbol(const std::string& s) const {
    return peek().kind == Token::Kind::Symbol && peek().text == s;
  }
  /// True at "(head": the head is peek(1).
  [[nodiscard]] bool at_form(const char* head) const {
    return peek().kind == Token::Kind::LParen && peek(1).kind == Token::Kind::Symbol && peek(1).text == head;
  }
  static std::string describe(const Token& t) {
    switch (t.kind) {
      case Token::Kind::LParen: return "'('";
      case Token::Kind::RParen: return "')'";
      case Token::Kind::End: return "end of file";
      case Token::Kind::Symbol: return "'" + t.text + "'";
    }
    return "?";
  }

 private:
  std::vector<Token> tokens_;
  std::shared_ptr<const std::string> file_;
  std::size_t pos_ = 0;
};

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

bool is_variable(const std::string& s) { return !s.empty() && s[0] == '?'; }
bool is_keyword(const std::string& s) { return !s.empty() && s[0] == ':'; }

/// A non-negative integer, as action costs and function values must be.
std::optional<int> parse_cost_number(const std::string& s) {
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || v < 0) return std::nullopt;
  return v;
}
bool looks_numeric(const std::string& s) { return !s.empty() && (std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '-' || s[0] == '.'); }

/// Reads the type after '-': a name, or (either a b ...) in its canonical form.
std::string parse_type_name(Cursor& c, bool either_allowed) {
  if (c.at_form("either")) {
    const Token& open = c.peek();
    if (!either_allowed) c.fail(open, "a type name after '-' (an 'either' type cannot be a parent type)");
    c.next();
    c.next();
    std::set<std::string> members;
    while (!c.at_rparen()) {
      const Token& m = c.expect_symbol("a type name in 'either'");
      if (is_variable(m.text) || is_keyword(m.text)) c.fail(m, "a type name in 'either'");
      members.insert(m.text);
    }
    c.expect_rparen("'either'");
    if (members.empty()) throw PddlError(c.at(open), "'either' with no types");
    if (members.size() == 1) return *members.begin();
    std::string name = "(either";
    for (const auto& m : members) name += " " + m;
    return name + ")";
  }
  const Token& ty = c.expect_symbol("a type name after '-'");
  if (is_variable(ty.text) || is_keyword(ty.text)) c.fail(ty, "a type name after '-'");
  return ty.text;
}

/// Reads "a b - t c d - u e" up to the closing paren (not consumed).
std::vector<TypedName> parse_typed_list(Cursor& c, bool variables, const std::string& what, bool either_allowed = true) {
  std::vector<TypedName> out;
  std::size_t untyped_from = 0;
  while (!c.at_rparen()) {
    const Token& t = c.peek();
    if (t.kind != Token::Kind::Symbol) c.fail(t, what);
    if (t.text == "-") {
      c.next();
      if (untyped_from == out.size()) throw PddlError(c.at(t), "'-' with no names before it in " + what);
      const std::string type = parse_type_name(c, either_allowed);
      for (std::size_t k = untyped_from; k < out.size(); ++k) out[k].type = type;
      untyped_from = out.size();
      continue;
    }
    if (variables != is_variable(t.text) || is_keyword(t.text))
      c.fail(t, variables ? "a variable (?name) in " + what : "a name in " + what);
    if (variables && t.text.size() == 1) c.fail(t, "a variable name after '?' in " + what);
    out.push_back({t.text, "object", c.at(t)});
    c.next();
  }
  return out;
}

/// Parses "(pred arg...)" into an Atom; no checks.
Atom parse_atom(Cursor& c, const std::string& what) {
  c.expect_lparen(what);
  const Token& head = c.expect_symbol("a predicate name in ", what);
  if (is_variable(head.text) || is_keyword(head.text)) c.fail(head, "a predicate name in " + what);
  Atom a{head.text, {}, c.at(head)};
  while (!c.at_rparen()) {
    const Token& t = c.peek();
    if (t.kind != Token::Kind::Symbol || is_keyword(t.text)) c.fail(t, "an argument or ')' in " + what);
    a.args.push_back(t.text);
    c.next();
  }
  c.expect_rparen(what);
  return a;
}

/// Checks the declared requirements; returns them with the ones they imply.
std::vector<std::string> parse_requirements(Cursor& c) {
  std::vector<std::string> out;
  auto add = [&](const std::string& r) {
    if (std::find(out.begin(), out.end(), r) == out.end()) out.push_back(r);
  };
  while (!c.at_rparen()) {
    const Token& t = c.expect_symbol("a requirement such as :strips");
    if (!kSupportedRequirements.count(t.text)) {
      throw PddlError(c.at(t), "unsupported requirement '" + t.text + "': " + unsupported_requirement_reason(t.text) +
                                   " (supported: :strips :typing :negative-preconditions :equality "
                                   ":disjunctive-preconditions :existential-preconditions :universal-preconditions "
                                   ":quantified-preconditions :conditional-effects :adl :action-costs "
                                   ":derived-predicates)");
    }
    add(t.text);
    const auto it = kImpliedRequirements.find(t.text);
    if (it != kImpliedRequirements.end())
      for (const auto& r : it->second) add(r);
  }
  return out;
}

/// The requirements a file may rely on, and the warnings for the supported constructs it uses
/// without them. Fast Downward reads a construct whatever the requirements say, and IPC
/// domains rely on that (docs/planner.md lists the benchmark tasks that did), so octamp reads
/// them too: refusing only made users edit files every other planner reads. Each missing
/// requirement is reported once, at its first use: one declaration fixes every use.
/// Requirements octamp does not support stay errors (parse_requirements and the numeric
/// forms), declared or not.
class RequirementUse {
 public:
  explicit RequirementUse(std::vector<PddlWarning>& out) : out_(out) {}

  void declare(const std::vector<std::string>& requirements) { declared_.insert(requirements.begin(), requirements.end()); }
  /// A requirement already reported for another file (the domain, for its problem).
  void already_reported(const std::string& requirement) { reported_.insert(requirement); }
  [[nodiscard]] bool declares(std::string_view requirement) const { return declared_.count(requirement) > 0; }

  /// A construct at `at` needs `requirement`. `used()` gives the start of the message, e.g.
  /// "'forall' used in the precondition of 'a'"; it is only called when a warning is due, so
  /// the common (declared) case assembles no text.
  template <typename Used>
  void need(std::string_view requirement, const SourceLocation& at, Used&& used) {
    if (declares(requirement) || reported_.count(requirement)) return;
    reported_.emplace(requirement);
    out_.push_back({at, std::string(requirement),
                    used() + " without declaring " + std::string(requirement) + " (accepted, as Fast Downward does)"});
  }

 private:
  std::set<std::string, std::less<>> declared_;  // with the ones they imply (:adl -> its parts)
  std::set<std::string, std::less<>> reported_;
  std::vector<PddlWarning>& out_;
};

/// Variables in scope (innermost last) and the objects a name may denote.
struct Scope {
  std::vector<std::pair<std::string, std::string>> vars;  ///< variable -> type
  const std::map<std::string, std::string>* objects = nullptr;
  std::string unbound_prefix = "unknown variable";  ///< how messages introduce an unbound variable
  std::string unbound_suffix = " (not a parameter or quantified variable)";

  [[nodiscard]] const std::string* type_of(const std::string& arg) const {
    if (is_variable(arg)) {
      for (auto it = vars.rbegin(); it != vars.rend(); ++it)
        if (it->first == arg) return &it->second;
      return nullptr;
    }
    const auto it = objects->find(arg);
    return it == objects->end() ? nullptr : &it->second;
  }
};

/// Semantic checks of atoms and terms against the domain.
class Checker {
 public:
  Checker(const Domain& d, RequirementUse& requirements) : d_(d), requirements_(requirements) {}

  void check_atom(const Atom& a, const Scope& scope, const std::string& where) const {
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

  void check_function_term(const Atom& a, const Scope& scope) const {
    const PredicateDecl* f = d_.find_function(a.predicate);
    if (!f) throw PddlError(a.where, "unknown function '" + a.predicate + "'");
    check_arguments(a, *f, "function", scope);
  }

 private:
  void check_arguments(const Atom& a, const PredicateDecl& p, const char* kind, const Scope& scope) const {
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

  std::string check_arg(const Atom& a, const std::string& arg, const Scope& scope) const {
    const std::string* t = scope.type_of(arg);
    if (!t) {
      if (is_variable(arg)) throw PddlError(a.where, scope.unbound_prefix + " '" + arg + "'" + scope.unbound_suffix);
      throw PddlError(a.where, "unknown object '" + arg + "'");
    }
    return *t;
  }

  const Domain& d_;
  RequirementUse& requirements_;  // not const: a use may add a warning
};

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

void check_typing_used(RequirementUse& requirements, const std::vector<TypedName>& names) {
  if (requirements.declares(":typing")) return;
  for (const auto& n : names)
    if (n.type != "object")
      requirements.need(":typing", n.where, [&] { return "a type ('" + n.name + " - " + n.type + "')"; });
}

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

/// Reads conditions and effects against a domain, checking names, types and requirements.
class FormulaReader {
 public:
  FormulaReader(Cursor& c, const Domain& d, Scope& scope, RequirementUse& requirements)
      : c_(c), d_(d), scope_(scope), requirements_(requirements), check_(d, requirements) {}

  /// A condition: (and ...), (or ...), (not ...), (imply a b), (exists (vars) c),
  /// (forall (vars) c), an atom or (); `what` names the context in messages.
  Condition condition(const std::string& what) {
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

  /// An effect, flattened into literal effects (with their forall variables and when
  /// conditions) and cost terms.
  void effect(const std::string& what, std::vector<Effect>& out, std::vector<CostTerm>& cost) {
    effect_into(what, {}, Condition{}, out, cost);
  }

 private:
  void need(std::string_view requirement, std::string_view what_used, const SourceLocation& at,
            const std::string& where) {
    requirements_.need(requirement, at, [&] { return std::string(what_used) + " used in " + where; });
  }

  std::vector<TypedName> quantified_variables(const std::string& what) {
    c_.expect_lparen("the variables of " + what);
    auto vars = parse_typed_list(c_, true, "the variables of " + what);
    c_.expect_rparen("the variables of " + what);
    check_typing_used(requirements_, vars);
    for (const auto& v : vars) check_type_known(d_, v);
    return vars;
  }

  void effect_into(const std::string& what, const std::vector<TypedName>& vars, const Condition& when,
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

  void literal_effect(Atom a, bool negated, const std::vector<TypedName>& vars, const Condition& when,
                      const std::string& what, std::vector<Effect>& out) const {
    if (a.is_equality()) throw PddlError(a.where, "'=' cannot be an effect");
    check_.check_atom(a, scope_, what);
    Effect e;
    if (!vars.empty()) e.vars = vars;  // copied only when there is something to copy
    if (!when.is_empty()) e.condition = when;
    e.literal = {std::move(a), negated};
    out.push_back(std::move(e));
  }

  CostTerm cost_increase(const std::string& what, const std::vector<TypedName>& vars, const Condition& when,
                         const SourceLocation& at) {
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

  Cursor& c_;
  const Domain& d_;
  Scope& scope_;
  RequirementUse& requirements_;
  Checker check_;
};

/// End of file inside a definition: the message names the opening paren, not a section.
[[noreturn]] void unclosed(const Cursor& c, const std::string& what, const SourceLocation& opened) {
  throw PddlError(c.here(), "unexpected end of file: missing ')' to close the " + what + " definition opened at " +
                                std::to_string(opened.line) + ":" + std::to_string(opened.column));
}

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

/// Runs `read`, which fills `parsed`; an error it throws leaves with the warnings `parsed` had
/// collected by then (PddlError::earlier_warnings), so they are not lost with the result.
template <typename Parsed, typename Read>
Parsed keeping_warnings(Parsed& parsed, Read&& read) {
  try {
    read();
  } catch (PddlError& e) {
    e.set_earlier_warnings(warning_texts(parsed.warnings));
    throw;
  }
  return std::move(parsed);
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

Domain parse_domain(std::string_view text, const std::string& file) {
  Cursor c(tokenize(text, file), file);
  Domain d;
  return keeping_warnings(d, [&] { read_domain(c, file, d); });
}

namespace {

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

Problem parse_problem(std::string_view text, const std::string& file, const Domain& d) {
  Cursor c(tokenize(text, file), file);
  Problem p;
  return keeping_warnings(p, [&] { read_problem(c, file, d, p); });
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw PddlError({path, 0, 0}, "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Domain load_domain(const std::string& path) { return parse_domain(read_text_file(path), path); }

Problem load_problem(const std::string& path, const Domain& domain) {
  return parse_problem(read_text_file(path), path, domain);
}

}  // namespace octamp::pddl
