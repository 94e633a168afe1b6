#include "core/execution/task_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <set>
#include <stdexcept>

#include "core/pddl/parser.hpp"
#include "core/planning/axiom_evaluator.hpp"
#include "core/planning/grounder.hpp"

namespace octamp::execution {

namespace {

// the index of `action` among the task's robot actions (goal tests left out); -1 if none
int index_of(const planning::GroundTask& task, const schema::SymbolicAction& action) {
  for (std::size_t i = 0; i < task.actions.size(); ++i) {
    const auto& a = task.actions[i];
    if (!a.internal && a.name == action.name && a.args == action.args) return static_cast<int>(i);
  }
  return -1;
}

const planning::GroundAction& find_action(const planning::GroundTask& task, const schema::SymbolicAction& action) {
  const int i = index_of(task, action);
  if (i < 0) throw std::invalid_argument("action '" + action.str() + "' is not an action of the grounded task");
  return task.actions[static_cast<std::size_t>(i)];
}

}  // namespace

TaskPlanner::TaskPlanner(const scenario::ScenarioSpec& spec, planning::SearchConfig config)
    : spec_(spec), domain_(pddl::load_domain(spec.domain.string())), config_(config) {}

namespace {

/// `atoms` as a packed state of `task` (atoms the task has no fact for are left out: they are
/// statics the grounder compiled away), with the derived facts its axioms give.
std::vector<std::uint64_t> packed(const planning::GroundTask& task, const std::vector<std::string>& atoms) {
  const planning::StateLayout layout(task.num_facts());
  std::vector<std::uint64_t> s(static_cast<std::size_t>(layout.words()), 0);
  for (const auto& a : atoms)
    if (const int f = task.find_fact(a); f >= 0) planning::StateLayout::set(s.data(), f);
  for (const int f : task.derived) planning::StateLayout::reset(s.data(), f);
  planning::AxiomEvaluator(task).evaluate(s.data());
  return s;
}

bool holds(const std::vector<int>& pos, const std::vector<int>& neg, const std::vector<std::uint64_t>& s) {
  for (const int f : pos)
    if (!planning::StateLayout::test(s.data(), f)) return false;
  for (const int f : neg)
    if (planning::StateLayout::test(s.data(), f)) return false;
  return true;
}

}  // namespace

std::vector<std::string> refusal_layout(const std::vector<std::string>& state, const std::vector<std::string>& table_parts) {
  std::vector<std::string> out;
  for (const auto& f : state) {
    const schema::SymbolicAction atom = schema::SymbolicAction::parse(f);
    const bool hand = std::find(atom.args.begin(), atom.args.end(), "hand") != atom.args.end();
    const bool part_top = atom.name == "on" && atom.args.size() == 2 &&
                          std::find(table_parts.begin(), table_parts.end(), atom.args[0]) != table_parts.end();
    if (hand || part_top) out.push_back(f);
  }
  std::sort(out.begin(), out.end());
  return out;
}

namespace {

// The refusals that apply to `task`, as the layouts they forbid their action in. A refusal whose
// action the task lacks, or whose layout holds a fact the task has no symbol for, names a
// state this task never reaches.
std::vector<planning::ForbiddenTransition> forbidden_in(const planning::GroundTask& task,
                                                        const std::vector<schemadb::RefusedAction>& refused,
                                                        const std::vector<std::string>& table_parts) {
  const planning::StateLayout layout(task.num_facts());
  std::vector<planning::ForbiddenTransition> out;
  for (const auto& r : refused) {
    const int index = index_of(task, r.action);
    if (index < 0) continue;
    planning::ForbiddenTransition t{std::vector<std::uint64_t>(static_cast<std::size_t>(layout.words()), 0), index};
    bool known = true;
    for (const auto& f : refusal_layout(r.state, table_parts)) {
      const int id = task.find_fact(f);
      if (id < 0) known = false;
      else planning::StateLayout::set(t.facts.data(), id);
    }
    if (known) out.push_back(std::move(t));
  }
  return out;
}

}  // namespace

PlanResult TaskPlanner::plan(const std::vector<std::string>& atoms,
                             const std::vector<schemadb::RefusedAction>& refused) const {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string text = scenario::problem_text(spec_, atoms, spec_.task + "-observed");
  const pddl::Problem problem = pddl::parse_problem(text, "<observed state>", domain_);
  PlanResult r;
  r.task = planning::ground(domain_, problem);
  const std::vector<planning::ForbiddenTransition> forbidden = forbidden_in(r.task, refused, spec_.table_parts);
  r.avoided = static_cast<int>(forbidden.size());
  planning::SearchResult s = planning::search(r.task, config_, forbidden);
  if (s.status == planning::SearchStatus::Unsolvable && !forbidden.empty()) {
    s = planning::search(r.task, config_);
    r.refusals_ignored = true;
  }
  r.status = s.status;
  for (const int a : s.plan) {
    const auto& ga = r.task.actions[static_cast<std::size_t>(a)];
    // the compiled goal test of a disjunctive or quantified goal is no step for the robot
    if (!ga.internal) r.plan.push_back({ga.name, ga.args});
  }
  r.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::vector<std::string> TaskPlanner::predict(const planning::GroundTask& task, const schema::SymbolicAction& action,
                                              const std::vector<std::string>& atoms) {
  const planning::GroundAction& a = find_action(task, action);
  const std::vector<std::uint64_t> before = packed(task, atoms);
  const auto name = [&](int f) { return task.facts[static_cast<std::size_t>(f)]; };
  for (const int f : a.pre)
    if (!planning::StateLayout::test(before.data(), f))
      throw std::invalid_argument("action '" + action.str() + "' is not applicable: " + name(f) + " does not hold");
  for (const int f : a.pre_neg)
    if (planning::StateLayout::test(before.data(), f))
      throw std::invalid_argument("action '" + action.str() + "' is not applicable: " + name(f) + " holds");
  // PDDL semantics: every condition read in the state before, all deletes, then all adds
  std::set<std::string> state(atoms.begin(), atoms.end());
  std::vector<int> del = a.del, add = a.add;
  for (const auto& e : a.conditional)
    if (holds(e.pre, e.pre_neg, before)) {
      del.insert(del.end(), e.del.begin(), e.del.end());
      add.insert(add.end(), e.add.begin(), e.add.end());
    }
  for (const int f : del) state.erase(name(f));
  for (const int f : add) state.insert(name(f));
  return {state.begin(), state.end()};
}

std::vector<std::string> TaskPlanner::adds(const planning::GroundTask& task, const schema::SymbolicAction& action,
                                           const std::vector<std::string>& atoms) {
  const planning::GroundAction& a = find_action(task, action);
  const std::vector<std::uint64_t> before = packed(task, atoms);
  std::set<std::string> out;
  for (const int f : a.add) out.insert(task.facts[static_cast<std::size_t>(f)]);
  for (const auto& e : a.conditional)
    if (holds(e.pre, e.pre_neg, before))
      for (const int f : e.add) out.insert(task.facts[static_cast<std::size_t>(f)]);
  return {out.begin(), out.end()};
}

bool TaskPlanner::goal_holds(const planning::GroundTask& task, const std::vector<std::string>& atoms) {
  std::vector<std::uint64_t> s = packed(task, atoms);
  if (planning::is_goal(task, s.data())) return true;
  // a compiled goal (disjunctive, quantified, or over derived facts) holds when its goal test
  // applies: the test adds the goal fact, which no observation contains
  for (const auto& a : task.actions) {
    if (!a.internal || !planning::is_applicable(a, s.data())) continue;
    std::vector<std::uint64_t> after = s;
    planning::apply(a, s.data(), after.data());
    if (planning::is_goal(task, after.data())) return true;
  }
  return false;
}

}  // namespace octamp::execution
