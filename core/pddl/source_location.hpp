#pragma once
// Where a piece of input text came from, for error messages that name file, line and column.

#include <memory>
#include <string>

namespace octamp::pddl {

/// A position in a named input (1-based line and column). The file name is shared between
/// all locations of one input, so every parsed atom can carry its location without a copy.
class SourceLocation {
 public:
  SourceLocation() : file_(empty()) {}
  SourceLocation(std::string file, int at_line, int at_column)
      : file_(std::make_shared<const std::string>(std::move(file))), line(at_line), column(at_column) {}
  SourceLocation(std::shared_ptr<const std::string> file, int at_line, int at_column)
      : file_(std::move(file)), line(at_line), column(at_column) {}

  [[nodiscard]] const std::string& file() const { return *file_; }
  [[nodiscard]] std::string str() const { return *file_ + ":" + std::to_string(line) + ":" + std::to_string(column); }

 private:
  static const std::shared_ptr<const std::string>& empty() {
    static const auto e = std::make_shared<const std::string>();
    return e;
  }
  std::shared_ptr<const std::string> file_;

 public:
  int line = 0;
  int column = 0;
};

}  // namespace octamp::pddl
