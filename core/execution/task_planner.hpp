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
#include "core/schemadb/refused_action.hpp"

namespace octamp::execution {

/// A plan from one observed state, with the ground task it was found in.
struct PlanResult {
  planning::SearchStatus status = planning::SearchStatus::LimitReached;
  std::vector<schema::SymbolicAction> plan;
  planning::GroundTask task;
  double milliseconds = 0.0;
  /// refused actions that this search left out (their state and action exist in the task)
  int avoided = 0;
  /// true: no plan avoids the refused actions, so this one was searched without avoiding them
  /// (a refusal is evidence from one attempt, not a proof; trying beats giving up)
  bool refusals_ignored = false;
};

/// What of a refused action's state a refusal holds for: what stands directly on each table part
/// and what the hand holds, how ("(on tablem redc)", "(in hand bottle)", "(side bottle hand)").
/// Which way up a vessel stands, and what is nested on it or poured into it, are left out:
/// whether the arm reaches past a neighbour is a matter of where things stand, so one failed
/// pour across the cup on the middle part holds for that cup turned over too (matched on the
/// whole state, a plan gets round a refused pour by turning that cup over and pouring across
/// it again). Sorted.
[[nodiscard]] std::vector<std::string> refusal_layout(const std::vector<std::string>& state,
                                                      const std::vector<std::string>& table_parts);

/// Plans a scenario's goal from observed states.
class TaskPlanner {
 public:
  /// Reads the scenario's domain. @throws pddl::PddlError naming the file.
  explicit TaskPlanner(const scenario::ScenarioSpec& spec, planning::SearchConfig config = {});

  /// Plans the goal from `atoms` (the true facts, "(on tablem whiteb)"), taking no refused
  /// action where the table is laid out as when it was refused (refusal_layout), unless no plan
  /// avoids them all.
  [[nodiscard]] PlanResult plan(const std::vector<std::string>& atoms,
                                const std::vector<schemadb::RefusedAction>& refused = {}) const;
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
