#pragma once
// The one error type for bad PDDL input: a located message ("file:line:col: cause").

#include <stdexcept>
#include <string>
#include <vector>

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
  /// The warnings ("file:line:col: warning: ...") the reader had given before it met this
  /// error: shown first, so fixing the error does not hide what the file also lacks.
  [[nodiscard]] const std::vector<std::string>& earlier_warnings() const { return earlier_warnings_; }
  void set_earlier_warnings(std::vector<std::string> warnings) { earlier_warnings_ = std::move(warnings); }

 private:
  SourceLocation where_;
  std::string cause_;
  std::vector<std::string> earlier_warnings_;
};

}  // namespace octamp::pddl
