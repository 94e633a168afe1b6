#include "core/pddl/lexer.hpp"

#include <array>

#include "core/pddl/pddl_error.hpp"

namespace octamp::pddl {

namespace {

// ASCII class table: PDDL is ASCII, and a table avoids locale-aware <cctype> calls per byte.
enum CharClass : unsigned char { kOther, kSpace, kSymbol, kQuestion };
constexpr std::array<unsigned char, 256> make_classes() {
  std::array<unsigned char, 256> t{};
  for (int c = 'a'; c <= 'z'; ++c) t[static_cast<std::size_t>(c)] = kSymbol;
  for (int c = 'A'; c <= 'Z'; ++c) t[static_cast<std::size_t>(c)] = kSymbol;
  for (int c = '0'; c <= '9'; ++c) t[static_cast<std::size_t>(c)] = kSymbol;
  // '<', '>', '+', '*', '/' only so that numeric PDDL reaches the parser, which names what is unsupported
  for (char c : {'-', '_', ':', '=', '.', '<', '>', '+', '*', '/'}) t[static_cast<unsigned char>(c)] = kSymbol;
  t[static_cast<unsigned char>('?')] = kQuestion;  // starts a symbol, never continues one
  for (char c : {' ', '\t', '\r', '\f', '\v'}) t[static_cast<unsigned char>(c)] = kSpace;
  return t;
}
constexpr auto kClasses = make_classes();

CharClass class_of(char c) { return static_cast<CharClass>(kClasses[static_cast<unsigned char>(c)]); }

}  // namespace

std::vector<Token> tokenize(std::string_view text, const std::string& file) {
  std::vector<Token> out;
  out.reserve(text.size() / 4);
  int line = 1;
  std::size_t line_start = 0;  // offset of the current line, for columns
  std::size_t i = 0;
  const std::size_t n = text.size();
  auto column = [&](std::size_t at) { return static_cast<int>(at - line_start) + 1; };
  while (i < n) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      line_start = ++i;
      continue;
    }
    if (c == ';') {
      while (i < n && text[i] != '\n') ++i;
      continue;
    }
    const CharClass k = class_of(c);
    if (k == kSpace) {
      ++i;
      continue;
    }
    if (c == '(' || c == ')') {
      out.push_back({c == '(' ? Token::Kind::LParen : Token::Kind::RParen, {}, line, column(i)});
      ++i;
      continue;
    }
    if (k == kSymbol || k == kQuestion) {
      // A '?' always starts a new symbol, as in Fast Downward: "(aircraft?a)" is "aircraft ?a".
      std::size_t j = i + 1;
      while (j < n && class_of(text[j]) == kSymbol) ++j;
      Token t{Token::Kind::Symbol, std::string(text.substr(i, j - i)), line, column(i)};
      for (char& ch : t.text)
        if (ch >= 'A' && ch <= 'Z') ch = static_cast<char>(ch - 'A' + 'a');
      out.push_back(std::move(t));
      i = j;
      continue;
    }
    throw PddlError({file, line, column(i)}, std::string("unexpected character '") + c + "'");
  }
  out.push_back({Token::Kind::End, "end of file", line, column(i)});
  return out;
}

}  // namespace octamp::pddl
