#include "core/execution/task_planner.hpp"

#include <algorithm>
#include <chrono>
#include <set>
#include <stdexcept>

#include "core/pddl/parser.hpp"
#include "core/planning/grounder.hpp"

namespace octamp::execution {

namespace {

const planning::GroundAction& find_action(const planning::GroundTask& task, const schema::SymbolicAction& action) {
  for (const auto& a : task.actions)
    if (a.name == action.name && a.args == action.args) return a;
  throw std::invalid_argument("action '" + action.str() + "' is not an action of the grounded task");
}

}  // namespace

TaskPlanner::TaskPlanner(const scenario::ScenarioSpec& spec, planning::SearchConfig config)
    : spec_(spec), domain_(pddl::load_domain(spec.domain.string())), config_(config) {}

PlanResult TaskPlanner::plan(const std::vector<std::string>& atoms) const {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string text = scenario::problem_text(spec_, atoms, spec_.task + "-observed");
  const pddl::Problem problem = pddl::parse_problem(text, "<observed state>", domain_);
  PlanResult r;
  r.task = planning::ground(domain_, problem);
  const planning::SearchResult s = planning::search(r.task, config_);
  r.status = s.status;
  for (const int a : s.plan) {
    const auto& ga = r.task.actions[static_cast<std::size_t>(a)];
    r.plan.push_back({ga.name, ga.args});
  }
  r.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::vector<std::string> TaskPlanner::predict(const planning::GroundTask& task, const schema::SymbolicAction& action,
                                              const std::vector<std::string>& atoms) {
  const planning::GroundAction& a = find_action(task, action);
  std::set<std::string> state(atoms.begin(), atoms.end());
  for (const int f : a.pre)
    if (!state.count(task.facts[static_cast<std::size_t>(f)]))
      throw std::invalid_argument("action '" + action.str() + "' is not applicable: " +
                                  task.facts[static_cast<std::size_t>(f)] + " does not hold");
  for (const int f : a.del) state.erase(task.facts[static_cast<std::size_t>(f)]);
  for (const int f : a.add) state.insert(task.facts[static_cast<std::size_t>(f)]);
  return {state.begin(), state.end()};
}

std::vector<std::string> TaskPlanner::adds(const planning::GroundTask& task, const schema::SymbolicAction& action) {
  const planning::GroundAction& a = find_action(task, action);
  std::vector<std::string> out;
  for (const int f : a.add) out.push_back(task.facts[static_cast<std::size_t>(f)]);
  std::sort(out.begin(), out.end());
  return out;
}

bool TaskPlanner::goal_holds(const planning::GroundTask& task, const std::vector<std::string>& atoms) {
  const std::set<std::string> state(atoms.begin(), atoms.end());
  for (const int f : task.goal_pos)
    if (!state.count(task.facts[static_cast<std::size_t>(f)])) return false;
  for (const int f : task.goal_neg)
    if (state.count(task.facts[static_cast<std::size_t>(f)])) return false;
  return true;
}

}  // namespace octamp::execution
