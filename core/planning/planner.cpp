#include "core/planning/planner.hpp"

#include <chrono>

#include "core/pddl/parser.hpp"
#include "core/pddl/pddl_error.hpp"
#include "core/planning/grounder.hpp"

namespace octamp::planning {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
}  // namespace

PlanningOutcome plan_problem(const pddl::Domain& domain, const pddl::Problem& problem, const SearchConfig& config) {
  PlanningOutcome out;
  out.warnings = domain.warnings;
  out.warnings.insert(out.warnings.end(), problem.warnings.begin(), problem.warnings.end());
  auto t0 = Clock::now();
  const GroundTask task = ground(domain, problem);
  out.times.ground = since(t0);
  out.num_facts = task.num_facts();
  out.num_actions = task.num_actions();
  t0 = Clock::now();
  const SearchResult r = search(task, config);
  out.times.search = since(t0);
  out.status = r.status;
  out.stats = r.stats;
  out.limit_hit = r.limit_hit;
  out.cost = r.cost;
  out.unit_cost = task.is_unit_cost();
  out.peak_search_memory_bytes = r.peak_memory_bytes;
  out.heuristic = r.heuristic;
  for (int a : r.plan) {
    const auto& ga = task.actions[static_cast<std::size_t>(a)];
    if (!ga.internal) out.plan.push_back({ga.name, ga.args});  // the compiled goal test is no step
  }
  return out;
}

PlanningOutcome plan_texts(const std::string& domain_text, const std::string& domain_file,
                           const std::string& problem_text, const std::string& problem_file,
                           const SearchConfig& config) {
  const auto t0 = Clock::now();
  const pddl::Domain d = pddl::parse_domain(domain_text, domain_file);
  const pddl::Problem p = [&] {
    try {
      return pddl::parse_problem(problem_text, problem_file, d);
    } catch (pddl::PddlError& e) {
      // the domain's warnings come first, as they would have on success
      std::vector<std::string> earlier = pddl::warning_texts(d.warnings);
      earlier.insert(earlier.end(), e.earlier_warnings().begin(), e.earlier_warnings().end());
      e.set_earlier_warnings(std::move(earlier));
      throw;
    }
  }();
  const double parse = since(t0);
  PlanningOutcome out = plan_problem(d, p, config);
  out.times.parse = parse;
  return out;
}

}  // namespace octamp::planning
