#pragma once
// The token layer the domain, problem and formula readers share: a cursor over the lexer's
// tokens whose expectations fail with located messages, and the forms every PDDL file uses
// (typed name lists, atoms, numbers). Internal to the readers; parser.hpp is the API.

#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/pddl/ast.hpp"
#include "core/pddl/lexer.hpp"
#include "core/pddl/pddl_error.hpp"

namespace octamp::pddl::detail {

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

inline bool is_variable(const std::string& s) { return !s.empty() && s[0] == '?'; }
inline bool is_keyword(const std::string& s) { return !s.empty() && s[0] == ':'; }

/// A non-negative integer, as action costs and function values must be.
[[nodiscard]] std::optional<int> parse_cost_number(const std::string& s);

/// Reads "a b - t c d - u e" up to the closing paren (not consumed); `what` names the list in
/// messages. An `either` type is allowed after '-' unless `either_allowed` is false.
[[nodiscard]] std::vector<TypedName> parse_typed_list(Cursor& c, bool variables, const std::string& what,
                                                      bool either_allowed = true);

/// Parses "(pred arg...)" into an Atom; no checks.
[[nodiscard]] Atom parse_atom(Cursor& c, const std::string& what);

/// End of file inside a definition: the message names the opening paren, not a section.
[[noreturn]] void unclosed(const Cursor& c, const std::string& what, const SourceLocation& opened);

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

}  // namespace octamp::pddl::detail
