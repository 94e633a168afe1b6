#pragma once
// Tokenises PDDL text into parentheses and lower-cased symbols; ';' starts a comment and '?'
// starts a new symbol even without a space before it.

#include <string>
#include <string_view>
#include <vector>

#include "core/pddl/source_location.hpp"

namespace octamp::pddl {

/// One lexical token. Symbols are lower-cased because PDDL names are case-insensitive.
struct Token {
  enum class Kind { LParen, RParen, Symbol, End };
  Kind kind = Kind::End;
  std::string text;
  int line = 0;
  int column = 0;
};

/// Splits `text` into tokens; the last one is always Kind::End.
/// @throws PddlError on a character PDDL does not allow.
[[nodiscard]] std::vector<Token> tokenize(std::string_view text, const std::string& file);

}  // namespace octamp::pddl
