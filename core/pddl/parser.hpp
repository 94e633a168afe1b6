#pragma once
// Reads PDDL domain and problem files into the checked lifted model (ast.hpp).
// Syntax errors, semantic errors (unknown predicate/object/type, arity, duplicates) and
// unsupported requirements throw PddlError naming file, line and column. A supported construct
// used without declaring its requirement is read, as Fast Downward reads it, and leaves a
// PddlWarning in the result's `warnings` for the caller to show.
// domain_reader.cpp and problem_reader.cpp read the two kinds of file; formula_reader.hpp
// the conditions and effects both hold; reader.hpp and requirements.hpp the tokens, common
// forms and requirements they share.

#include <string>
#include <string_view>

#include "core/pddl/ast.hpp"

namespace octamp::pddl {

/// Parses and checks a domain. `file` is only used in messages.
[[nodiscard]] Domain parse_domain(std::string_view text, const std::string& file);

/// Parses a problem and checks it against `domain`.
[[nodiscard]] Problem parse_problem(std::string_view text, const std::string& file, const Domain& domain);

/// Reads a whole file. @throws PddlError (line 0) when it cannot be read.
[[nodiscard]] std::string read_text_file(const std::string& path);

[[nodiscard]] Domain load_domain(const std::string& path);
[[nodiscard]] Problem load_problem(const std::string& path, const Domain& domain);

}  // namespace octamp::pddl
