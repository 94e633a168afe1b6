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
    config.limits.max_expansions = 2000;  // a hang is a bug; a hard problem is not
    (void)planning::plan_problem(domain, problem, config);
  } catch (const pddl::PddlError&) {
  }
  return 0;
}
