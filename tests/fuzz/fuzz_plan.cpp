// libFuzzer target: a plan file (VAL / Fast Downward format) read and validated against the
// stacking domain and its Table II problem. Only a result or a PddlError may come out.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/pddl/parser.hpp"
#include "core/pddl/pddl_error.hpp"
#include "core/planning/plan_validator.hpp"

namespace {

struct Task {
  octamp::pddl::Domain domain;
  octamp::pddl::Problem problem;
};

const Task& task() {
  using namespace octamp::pddl;
  static const Task t = [] {
    const std::string dir = std::string(OCTAMP_SOURCE_DIR) + "/scenarios/stacking";
    Domain d = load_domain(dir + "/domain.pddl");
    Problem p = load_problem(dir + "/problems/table2.pddl", d);
    return Task{std::move(d), std::move(p)};
  }();
  return t;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace octamp;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto plan = planning::parse_plan(text, "plan.txt");
    (void)planning::validate_plan(task().domain, task().problem, plan);
  } catch (const pddl::PddlError&) {
  }
  return 0;
}
