#pragma once
// Where a piece of input text came from, for error messages that name file, line and column.

#include <string>

namespace octamp::pddl {

/// A position in a named input (1-based line and column).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  [[nodiscard]] std::string str() const {
    return file + ":" + std::to_string(line) + ":" + std::to_string(column);
  }
};

}  // namespace octamp::pddl
