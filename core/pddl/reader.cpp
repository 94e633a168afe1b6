#include "core/pddl/reader.hpp"

#include <charconv>
#include <fstream>
#include <set>
#include <sstream>

#include "core/pddl/parser.hpp"

namespace octamp::pddl {

namespace detail {

namespace {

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

}  // namespace

std::optional<int> parse_cost_number(const std::string& s) {
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || v < 0) return std::nullopt;
  return v;
}

std::vector<TypedName> parse_typed_list(Cursor& c, bool variables, const std::string& what, bool either_allowed) {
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

void unclosed(const Cursor& c, const std::string& what, const SourceLocation& opened) {
  throw PddlError(c.here(), "unexpected end of file: missing ')' to close the " + what + " definition opened at " +
                                std::to_string(opened.line) + ":" + std::to_string(opened.column));
}

}  // namespace detail

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw PddlError({path, 0, 0}, "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace octamp::pddl
