#include "core/pddl/parser.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <unordered_set>

#include "core/pddl/lexer.hpp"
#include "core/pddl/pddl_error.hpp"

namespace octamp::pddl {

namespace {

const std::set<std::string> kSupportedRequirements = {":strips", ":typing", ":negative-preconditions",
                                                      ":equality"};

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

bool is_variable(const std::string& s) { return !s.empty() && s[0] == '?'; }
bool is_keyword(const std::string& s) { return !s.empty() && s[0] == ':'; }

/// Reads "a b - t c d - u e" up to the closing paren (not consumed).
std::vector<TypedName> parse_typed_list(Cursor& c, bool variables, const std::string& what) {
  std::vector<TypedName> out;
  std::size_t untyped_from = 0;
  while (!c.at_rparen()) {
    const Token& t = c.peek();
    if (t.kind != Token::Kind::Symbol) c.fail(t, what);
    if (t.text == "-") {
      c.next();
      if (untyped_from == out.size()) throw PddlError(c.at(t), "'-' with no names before it in " + what);
      const Token& ty = c.expect_symbol("a type name after '-'");
      if (is_variable(ty.text) || is_keyword(ty.text)) c.fail(ty, "a type name after '-'");
      for (std::size_t k = untyped_from; k < out.size(); ++k) out[k].type = ty.text;
      untyped_from = out.size();
      continue;
    }
    if (variables != is_variable(t.text) || is_keyword(t.text))
      c.fail(t, variables ? "a variable (?name) in " + what : "a name in " + what);
    out.push_back({t.text, "object", c.at(t)});
    c.next();
  }
  return out;
}

/// Parses "(pred arg...)" (after '(' was consumed? no: from '(') into an Atom; no checks.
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

/// Parses a literal: (pred ...) or (not (pred ...)).
Literal parse_literal(Cursor& c, const std::string& what) {
  if (c.peek().kind == Token::Kind::LParen && c.peek(1).kind == Token::Kind::Symbol && c.peek(1).text == "not") {
    c.next();
    c.next();
    Literal l{parse_atom(c, what), true};
    c.expect_rparen("'not'");
    return l;
  }
  return {parse_atom(c, what), false};
}

/// A conjunction of literals: (and l...) or a single literal or (); other connectives rejected.
std::vector<Literal> parse_conjunction(Cursor& c, const std::string& what) {
  std::vector<Literal> out;
  if (c.peek().kind == Token::Kind::LParen && c.peek(1).kind == Token::Kind::RParen) {
    c.next();
    c.next();
    return out;
  }
  if (c.peek().kind == Token::Kind::LParen && c.peek(1).kind == Token::Kind::Symbol) {
    const std::string& head = c.peek(1).text;
    if (head == "or" || head == "imply" || head == "exists" || head == "forall" || head == "when") {
      throw PddlError(c.at(c.peek(1)), "'" + head + "' is not supported in " + what +
                                           " (octamp reads the STRIPS subset: conjunctions of literals)");
    }
    if (head == "and") {
      c.next();
      c.next();
      while (!c.at_rparen()) {
        if (c.peek().kind != Token::Kind::LParen) c.fail(c.peek(), "a literal or ')' in " + what);
        auto inner = parse_conjunction(c, what);  // nested ands are flattened
        out.insert(out.end(), inner.begin(), inner.end());
      }
      c.expect_rparen("'and'");
      return out;
    }
  }
  out.push_back(parse_literal(c, what));
  return out;
}

/// Checks the declared requirements and remembers which ones were given.
std::vector<std::string> parse_requirements(Cursor& c) {
  std::vector<std::string> out;
  while (!c.at_rparen()) {
    const Token& t = c.expect_symbol("a requirement such as :strips");
    if (!kSupportedRequirements.count(t.text)) {
      throw PddlError(c.at(t), "unsupported requirement '" + t.text +
                                   "' (supported: :strips :typing :negative-preconditions :equality)");
    }
    out.push_back(t.text);
  }
  return out;
}

bool has_requirement(const std::vector<std::string>& reqs, const std::string& r) {
  return std::find(reqs.begin(), reqs.end(), r) != reqs.end();
}

/// Semantic checks shared by domain and problem for one atom.
class Checker {
 public:
  explicit Checker(const Domain& d) : d_(d) {}

  /// `type_of` maps an argument (variable or object) to its type, or nullptr if unknown.
  template <typename TypeOf>
  void check_atom(const Atom& a, TypeOf&& type_of, const std::string& where) const {
    if (a.is_equality()) {
      if (!has_requirement(d_.requirements, ":equality"))
        throw PddlError(a.where, "'=' used in " + where + " but the domain does not declare :equality");
      if (a.args.size() != 2)
        throw PddlError(a.where, "'=' takes 2 arguments, " + std::to_string(a.args.size()) + " given");
      for (const auto& arg : a.args) check_arg(a, arg, type_of);
      return;
    }
    const PredicateDecl* p = d_.find_predicate(a.predicate);
    if (!p) throw PddlError(a.where, "unknown predicate '" + a.predicate + "' in " + where);
    if (p->params.size() != a.args.size()) {
      throw PddlError(a.where, "predicate '" + a.predicate + "' takes " + std::to_string(p->params.size()) +
                                   " argument(s), " + std::to_string(a.args.size()) + " given");
    }
    for (std::size_t k = 0; k < a.args.size(); ++k) {
      const std::string t = check_arg(a, a.args[k], type_of);
      const std::string& want = p->params[k].type;
      // Accept either direction of subtyping for variables (the grounder filters by the object);
      // for objects the type must fit the predicate's parameter.
      const bool ok = d_.is_subtype(t, want) || (is_variable(a.args[k]) && d_.is_subtype(want, t));
      if (!ok) {
        throw PddlError(a.where, "argument " + std::to_string(k + 1) + " of '" + a.predicate + "' is '" +
                                     a.args[k] + "' of type '" + t + "', expected type '" + want + "'");
      }
    }
  }

 private:
  template <typename TypeOf>
  std::string check_arg(const Atom& a, const std::string& arg, TypeOf&& type_of) const {
    const std::string* t = type_of(arg);
    if (!t) {
      if (is_variable(arg)) throw PddlError(a.where, "unknown variable '" + arg + "' (not a parameter)");
      throw PddlError(a.where, "unknown object '" + arg + "'");
    }
    return *t;
  }

  const Domain& d_;
};

void check_type_known(const Domain& d, const TypedName& n) {
  if (n.type != "object" && !d.type_parent.count(n.type))
    throw PddlError(n.where, "unknown type '" + n.type + "' of '" + n.name + "'");
}

void check_typing_used(const Domain& d, const std::vector<TypedName>& names) {
  if (has_requirement(d.requirements, ":typing")) return;
  for (const auto& n : names)
    if (n.type != "object")
      throw PddlError(n.where, "'" + n.name + "' is typed but the domain does not declare :typing");
}

void parse_types(Cursor& c, Domain& d) {
  const auto types = parse_typed_list(c, false, ":types");
  for (const auto& t : types) {
    if (t.name == "object") continue;
    if (d.type_parent.count(t.name)) throw PddlError(t.where, "duplicate type '" + t.name + "'");
    d.type_parent[t.name] = t.type;
  }
  // Parents named but never declared are implicit subtypes of object, as PDDL allows.
  std::vector<std::string> implicit;
  for (const auto& [name, parent] : d.type_parent)
    if (parent != "object" && !d.type_parent.count(parent)) implicit.push_back(parent);
  for (const auto& p : implicit) d.type_parent[p] = "object";
  for (const auto& entry : d.type_parent) {
    const std::string& name = entry.first;  // a plain name: clang 14 cannot capture a structured binding
    std::string t = entry.second;
    for (std::size_t steps = 0; t != "object"; ++steps) {
      if (t == name || steps > d.type_parent.size()) {
        const auto it = std::find_if(types.begin(), types.end(), [&](const TypedName& n) { return n.name == name; });
        throw PddlError(it != types.end() ? it->where : c.here(), "type '" + name + "' derives from itself");
      }
      t = d.type_parent.at(t);
    }
  }
}

/// End of file inside a definition: the message names the opening paren, not a section.
[[noreturn]] void unclosed(const Cursor& c, const std::string& what, const SourceLocation& opened) {
  throw PddlError(c.here(), "unexpected end of file: missing ')' to close the " + what + " definition opened at " +
                                std::to_string(opened.line) + ":" + std::to_string(opened.column));
}

ActionSchema parse_action(Cursor& c, const Domain& d, const SourceLocation& where) {
  ActionSchema a;
  const Token& name = c.expect_symbol("an action name");
  if (is_keyword(name.text) || is_variable(name.text)) c.fail(name, "an action name");
  a.name = name.text;
  a.where = where;
  bool seen_params = false, seen_pre = false, seen_eff = false;
  while (!c.at_rparen()) {
    const Token& kw = c.expect_symbol(":parameters, :precondition or :effect");
    if (kw.text == ":parameters") {
      if (seen_params) throw PddlError(c.at(kw), "duplicate :parameters in action '" + a.name + "'");
      seen_params = true;
      c.expect_lparen(":parameters");
      a.params = parse_typed_list(c, true, ":parameters of '" + a.name + "'");
      c.expect_rparen(":parameters");
    } else if (kw.text == ":precondition") {
      if (seen_pre) throw PddlError(c.at(kw), "duplicate :precondition in action '" + a.name + "'");
      seen_pre = true;
      a.precondition = parse_conjunction(c, "the precondition of '" + a.name + "'");
    } else if (kw.text == ":effect") {
      if (seen_eff) throw PddlError(c.at(kw), "duplicate :effect in action '" + a.name + "'");
      seen_eff = true;
      for (auto& l : parse_conjunction(c, "the effect of '" + a.name + "'")) {
        if (l.atom.is_equality()) throw PddlError(l.atom.where, "'=' cannot be an effect");
        (l.negated ? a.del : a.add).push_back(std::move(l.atom));
      }
    } else {
      c.fail(kw, ":parameters, :precondition or :effect in action '" + a.name + "'");
    }
  }
  c.expect_rparen("the action '" + a.name + "'");

  // Semantic checks.
  check_typing_used(d, a.params);
  std::map<std::string, std::string> scope;
  for (const auto& p : a.params) {
    check_type_known(d, p);
    if (!scope.emplace(p.name, p.type).second)
      throw PddlError(p.where, "duplicate parameter '" + p.name + "' in action '" + a.name + "'");
  }
  std::map<std::string, std::string> constants;
  for (const auto& k : d.constants) constants.emplace(k.name, k.type);
  auto type_of = [&](const std::string& arg) -> const std::string* {
    auto& table = is_variable(arg) ? scope : constants;
    const auto it = table.find(arg);
    return it == table.end() ? nullptr : &it->second;
  };
  Checker check(d);
  const std::string in_pre = "the precondition of '" + a.name + "'";
  const std::string in_eff = "the effect of '" + a.name + "'";
  for (const auto& l : a.precondition) {
    if (l.negated && !l.atom.is_equality() && !has_requirement(d.requirements, ":negative-preconditions"))
      throw PddlError(l.atom.where, "negative precondition in '" + a.name +
                                        "' but the domain does not declare :negative-preconditions");
    check.check_atom(l.atom, type_of, in_pre);
  }
  for (const auto& e : a.add) check.check_atom(e, type_of, in_eff);
  for (const auto& e : a.del) check.check_atom(e, type_of, in_eff);
  return a;
}

}  // namespace

Domain parse_domain(std::string_view text, const std::string& file) {
  Cursor c(tokenize(text, file), file);
  Domain d;
  d.file = file;
  const SourceLocation opened = c.here();
  c.expect_lparen("the domain definition");
  c.expect_keyword("define");
  c.expect_lparen("the domain name");
  c.expect_keyword("domain");
  d.name = c.expect_symbol("a domain name").text;
  c.expect_rparen("the domain name");

  std::set<std::string> seen_sections;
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
    } else if (section == ":types") {
      if (!has_requirement(d.requirements, ":typing"))
        throw PddlError(kw_at, ":types given but the domain does not declare :typing");
      parse_types(c, d);
    } else if (section == ":constants") {
      auto ks = parse_typed_list(c, false, ":constants");
      check_typing_used(d, ks);
      for (auto& k : ks) {
        check_type_known(d, k);
        for (const auto& prev : d.constants)
          if (prev.name == k.name) throw PddlError(k.where, "duplicate constant '" + k.name + "'");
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
        check_typing_used(d, p.params);
        for (const auto& prm : p.params) check_type_known(d, prm);
        d.predicates.push_back(std::move(p));
      }
    } else if (section == ":action") {
      auto a = parse_action(c, d, kw_at);
      if (d.find_action(a.name)) throw PddlError(kw_at, "duplicate action '" + a.name + "'");
      d.actions.push_back(std::move(a));
      continue;  // parse_action consumed the closing paren
    } else {
      c.fail(kw, "a domain section (:requirements, :types, :constants, :predicates, :action)");
    }
    c.expect_rparen("the section '" + section + "'");
  }
  c.expect_rparen("the domain definition");
  if (c.peek().kind != Token::Kind::End) c.fail(c.peek(), "end of file after the domain definition");
  return d;
}

Problem parse_problem(std::string_view text, const std::string& file, const Domain& d) {
  Cursor c(tokenize(text, file), file);
  Problem p;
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
  auto type_of = [&](const std::string& arg) -> const std::string* {
    const auto it = types.find(arg);
    return it == types.end() ? nullptr : &it->second;
  };
  Checker check(d);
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
      parse_requirements(c);
    } else if (section == ":objects") {
      auto objs = parse_typed_list(c, false, ":objects");
      check_typing_used(d, objs);
      for (auto& o : objs) {
        check_type_known(d, o);
        if (types.count(o.name)) {
          const bool constant = std::any_of(d.constants.begin(), d.constants.end(),
                                            [&](const TypedName& k) { return k.name == o.name; });
          throw PddlError(o.where, "duplicate object '" + o.name + "'" +
                                       (constant ? " (already a constant of domain '" + d.name + "')" : ""));
        }
        types.emplace(o.name, o.type);
        p.objects.push_back(std::move(o));
      }
    } else if (section == ":init") {
      while (!c.at_rparen()) {
        if (c.peek().kind == Token::Kind::LParen && c.peek(1).kind == Token::Kind::Symbol &&
            c.peek(1).text == "not")
          throw PddlError(c.at(c.peek(1)), "negative literal in :init (the initial state lists true atoms only)");
        Atom a = parse_atom(c, ":init");
        if (a.is_equality()) throw PddlError(a.where, "'=' cannot appear in :init");
        for (const auto& arg : a.args)
          if (is_variable(arg)) throw PddlError(a.where, "variable '" + arg + "' in :init");
        check.check_atom(a, type_of, ":init");
        // duplicates are legal and dropped; a set keeps this linear for large initial states
        if (init_seen.insert(a.str()).second) p.init.push_back(std::move(a));
      }
    } else if (section == ":goal") {
      have_goal = true;
      p.goal = parse_conjunction(c, ":goal");
      for (const auto& l : p.goal) {
        for (const auto& arg : l.atom.args)
          if (is_variable(arg)) throw PddlError(l.atom.where, "variable '" + arg + "' in :goal");
        check.check_atom(l.atom, type_of, ":goal");
      }
    } else {
      c.fail(kw, "a problem section (:domain, :requirements, :objects, :init, :goal)");
    }
    c.expect_rparen("the section '" + section + "'");
  }
  c.expect_rparen("the problem definition");
  if (c.peek().kind != Token::Kind::End) c.fail(c.peek(), "end of file after the problem definition");
  if (p.domain_name.empty()) throw PddlError({file, 1, 1}, "problem has no (:domain ...) section");
  if (!have_goal) throw PddlError({file, 1, 1}, "problem has no (:goal ...) section");
  for (const auto& k : d.constants) p.objects.push_back(k);
  return p;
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
