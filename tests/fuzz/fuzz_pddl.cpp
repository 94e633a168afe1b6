// libFuzzer target: a PDDL domain, optionally followed by a NUL byte and a problem. Parsed,
// grounded and searched (bounded); the only way out is a result or a PddlError.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/pddl/parser.hpp"
#include "core/pddl/pddl_error.hpp"
#include "core/planning/planner.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace octamp;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto cut = text.find('\0');
  try {
    const pddl::Domain domain = pddl::parse_domain(text.substr(0, cut), "domain.pddl");
    if (cut == std::string_view::npos) return 0;
    const pddl::Problem problem = pddl::parse_problem(text.substr(cut + 1), "problem.pddl", domain);
    planning::SearchConfig config;
    // a hang is a bug, a hard problem is not: the search ends at its own limits (and must free
    // everything when it does). A node limit alone is not enough: an operator whose
    // precondition the mutator deleted grounds to every argument tuple, and 2000 expansions of
    // ~600 successors each took over 1 s under the sanitizers (the first CI finding)
    config.limits.max_expansions = 500;
    config.limits.max_seconds = 0.2;
    (void)planning::plan_problem(domain, problem, config);
  } catch (const pddl::PddlError&) {
  }
  return 0;
}
