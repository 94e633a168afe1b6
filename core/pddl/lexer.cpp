#include "core/pddl/lexer.hpp"

#include <cctype>

#include "core/pddl/pddl_error.hpp"

namespace octamp::pddl {

namespace {
bool is_symbol_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  return std::isalnum(u) || c == '-' || c == '_' || c == '?' || c == ':' || c == '=' || c == '.';
}
}  // namespace

std::vector<Token> tokenize(std::string_view text, const std::string& file) {
  std::vector<Token> out;
  int line = 1;
  int column = 1;
  std::size_t i = 0;
  auto advance = [&](std::size_t n) {
    for (std::size_t k = 0; k < n; ++k, ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
  };
  while (i < text.size()) {
    const char c = text[i];
    if (c == ';') {
      while (i < text.size() && text[i] != '\n') advance(1);
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c))) {
      advance(1);
      continue;
    }
    if (c == '(' || c == ')') {
      out.push_back({c == '(' ? Token::Kind::LParen : Token::Kind::RParen, std::string(1, c), line, column});
      advance(1);
      continue;
    }
    if (is_symbol_char(c)) {
      Token t{Token::Kind::Symbol, {}, line, column};
      while (i < text.size() && is_symbol_char(text[i])) {
        t.text.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(text[i]))));
        advance(1);
      }
      out.push_back(std::move(t));
      continue;
    }
    throw PddlError({file, line, column}, std::string("unexpected character '") + c + "'");
  }
  out.push_back({Token::Kind::End, "end of file", line, column});
  return out;
}

}  // namespace octamp::pddl
