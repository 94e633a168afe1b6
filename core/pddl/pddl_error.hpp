#pragma once
// The one error type for bad PDDL input: a located message ("file:line:col: cause").

#include <stdexcept>
#include <string>

#include "core/pddl/source_location.hpp"

namespace octamp::pddl {

/// Bad input: malformed syntax or a semantic error (unknown name, arity, duplicate, type).
class PddlError : public std::runtime_error {
 public:
  PddlError(SourceLocation where, const std::string& cause)
      : std::runtime_error(where.str() + ": error: " + cause), where_(std::move(where)), cause_(cause) {}

  [[nodiscard]] const SourceLocation& where() const { return where_; }
  /// The message without the location prefix.
  [[nodiscard]] const std::string& cause() const { return cause_; }

 private:
  SourceLocation where_;
  std::string cause_;
};

}  // namespace octamp::pddl
