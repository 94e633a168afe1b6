#pragma once
// The paper's knowledge-base notation for schemata, printed and parsed:
//
//   schema(node_name(Obj), [(child_1(Obj), pre_1), ..., (child_j(Obj), pre_j)], post)
//   schema(child_1(Obj), [], post_1)
//
// One clause per node; a child's releasers sit in its parent's list, its post-conditions in its
// own clause. Conditions are terms  name[(term, ...)]{.field}  joined by " & ", or TRUE when
// empty. '%' starts a comment; a clause may end with '.'. print() output parses back to the same
// schemata and prints back byte for byte. Motion primitives and emphasis are not part of the
// notation (the schema database stores primitives next to it).
//
// Grammar:
//   kb       := clause*
//   clause   := "schema" "(" head "," "[" [child {"," child}] "]" "," conds ")" ["."]
//   child    := "(" head "," conds ")"
//   head     := name ["(" name ")"]
//   conds    := "TRUE" | term {"&" term}
//   term     := name ["(" term {"," term} ")"] {"." name}
//   name     := [A-Za-z0-9_-]+   (TRUE is reserved)

#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/schema/behaviour.hpp"

namespace octamp::schema {

/// Malformed knowledge-base text: "file:line:column: error: cause".
class KnowledgeBaseError : public std::runtime_error {
 public:
  KnowledgeBaseError(std::string file, int line, int column, const std::string& cause);

  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] int column() const { return column_; }
  [[nodiscard]] const std::string& cause() const { return cause_; }

 private:
  std::string file_;
  int line_ = 0;
  int column_ = 0;
  std::string cause_;
};

/// Clauses of one schema, root first, then depth-first, one per line.
/// @throws std::invalid_argument if a label, object or condition is not valid notation.
[[nodiscard]] std::string print_schema(const Schema& schema);
/// Several schemata separated by blank lines.
[[nodiscard]] std::string print_knowledge_base(std::span<const Schema> schemata);

/// Every tree in the text, roots in order of appearance. @throws KnowledgeBaseError on syntax
/// errors, duplicate clauses, children without a clause, a node with two parents, or cycles.
[[nodiscard]] std::vector<Schema> parse_knowledge_base(std::string_view text, const std::string& file = "<text>");
/// Exactly one tree. @throws KnowledgeBaseError otherwise.
[[nodiscard]] Schema parse_schema(std::string_view text, const std::string& file = "<text>");

/// Reads and parses a knowledge-base file; errors name `path`.
/// @throws KnowledgeBaseError (line 0) if the file cannot be read, or as parse_knowledge_base().
[[nodiscard]] std::vector<Schema> load_knowledge_base(const std::string& path);
/// Writes print_knowledge_base(schemata) to `path` via a temporary file renamed into place, so
/// a crash never leaves a half-written file. @throws std::runtime_error naming the path.
void save_knowledge_base(const std::string& path, std::span<const Schema> schemata);

/// Canonical spelling of one condition term ("on(a,b)" → "on(a, b)").
/// @throws std::invalid_argument if `text` is not one term.
[[nodiscard]] Condition canonical_condition(std::string_view text);
/// A planner atom as a condition: ("on", {"tablem", "whiteb"}) → "on(tablem, whiteb)",
/// negated → "not(on(tablem, whiteb))".
[[nodiscard]] Condition condition_from_atom(std::string_view predicate, std::span<const std::string> args,
                                            bool negated = false);

}  // namespace octamp::schema
