#pragma once
// The symbolic side of the execution loop: plans from an observed state and predicts what each
// planned action should change, so that the state read off the physics afterwards can be
// compared with the operator's effects.

#include <string>
#include <vector>

#include "core/pddl/ast.hpp"
#include "core/planning/ground_task.hpp"
#include "core/planning/search.hpp"
#include "core/scenario/scenario_spec.hpp"
#include "core/schema/symbolic_action.hpp"

namespace octamp::execution {

/// A plan from one observed state, with the ground task it was found in.
struct PlanResult {
  planning::SearchStatus status = planning::SearchStatus::LimitReached;
  std::vector<schema::SymbolicAction> plan;
  planning::GroundTask task;
  double milliseconds = 0.0;
};

/// Plans a scenario's goal from observed states.
class TaskPlanner {
 public:
  /// Reads the scenario's domain. @throws pddl::PddlError naming the file.
  explicit TaskPlanner(const scenario::ScenarioSpec& spec, planning::SearchConfig config = {});

  /// Plans the goal from `atoms` (the true facts, "(on tablem whiteb)").
  [[nodiscard]] PlanResult plan(const std::vector<std::string>& atoms) const;
  /// The state after `action` in `task` from `atoms`, sorted: its effects, and those of its
  /// conditional effects whose conditions hold in `atoms` (derived facts evaluated).
  /// @throws std::invalid_argument when the action is not in the task or not applicable.
  [[nodiscard]] static std::vector<std::string> predict(const planning::GroundTask& task,
                                                        const schema::SymbolicAction& action,
                                                        const std::vector<std::string>& atoms);
  /// The atoms `action` adds in `task` from `atoms` (conditional adds that trigger there
  /// included), sorted. @throws std::invalid_argument when unknown.
  [[nodiscard]] static std::vector<std::string> adds(const planning::GroundTask& task, const schema::SymbolicAction& action,
                                                     const std::vector<std::string>& atoms);
  /// True when the goal of `task` holds in `atoms`; a goal the grounder compiled into a goal
  /// test (disjunctive, quantified, over derived facts) is evaluated through that test.
  [[nodiscard]] static bool goal_holds(const planning::GroundTask& task, const std::vector<std::string>& atoms);

 private:
  scenario::ScenarioSpec spec_;
  pddl::Domain domain_;
  planning::SearchConfig config_;
};

}  // namespace octamp::execution
