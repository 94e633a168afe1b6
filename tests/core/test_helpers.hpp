#pragma once
// Small helpers shared by the planner tests: load files from the source tree.
#include <string>

#include "core/pddl/parser.hpp"

namespace octamp::test {

inline std::string source_path(const std::string& rel) { return std::string(OCTAMP_SOURCE_DIR) + "/" + rel; }

inline pddl::Domain domain_file(const std::string& rel) { return pddl::load_domain(source_path(rel)); }

inline pddl::Problem problem_file(const std::string& rel, const pddl::Domain& d) {
  return pddl::load_problem(source_path(rel), d);
}

}  // namespace octamp::test
