#pragma once
// A task's scenario file (scenarios/<task>/scenario.yaml, documented in scenarios/README.md):
// which scene, which objects with which PDDL types and scene bodies, the table parts, the
// domain and goal, and how initial states are randomised. Plain data with documented units.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/predicates/predicate_reader.hpp"
#include "core/statespace/initial_states.hpp"

namespace octamp::scenario {

/// Bad scenario file: the message names the file, the line and column, and the cause.
class ScenarioError : public std::runtime_error {
 public:
  explicit ScenarioError(const std::string& m) : std::runtime_error(m) {}
};

/// One manipulable object of the task.
struct ScenarioObject {
  std::string name;   ///< PDDL name, lower-case (e.g. "whiteb")
  std::string type;   ///< PDDL type (e.g. "box", "cup")
  std::string body;   ///< body name in the scene (e.g. "whiteB")
  bool holds_objects = false;  ///< an open vessel another object can be inside (cups)
};

/// How a random initial configuration is drawn around the symbolic state.
struct Randomisation {
  double position_jitter = 0.01;  ///< m: uniform in [-j, j] on x and y around the part centre
  double yaw_jitter_deg = 15.0;   ///< deg: uniform in [-a, a] about the vertical
  double settle_time = 1.0;       ///< s of simulated time the scene settles before it is read
  double drop_height = 0.002;     ///< m: objects are placed this far above their support
};

/// How plan steps become action-context keys and which object a schema's motions follow.
struct ContextKeying {
  /// Object types whose members are keyed by their type name (stacking: "box", so box colours
  /// are ignored, paper Sec. IV). Table parts and other objects keep their names.
  std::vector<std::string> abstract_types;
  /// Per operator, the 1-based argument naming the target object: the object whose frame the
  /// demonstrated motion is learned in and around which the surveillance sphere is kept
  /// (a pick follows the object picked, a place the support it goes onto). Operators not
  /// listed take their first argument.
  std::vector<std::pair<std::string, int>> schema_targets;

  /// The target argument index (0-based) of `action`.
  [[nodiscard]] int target_argument(const std::string& action) const;
};

/// Where a task's random initial states come from: every state the domain reaches from the
/// :init of `reachable_from` in which each `keep` literal holds (paths absolute). They are
/// sorted by their atoms, or listed in the order of the file `order` (a state per line), which
/// must hold exactly those states.
struct InitialStateSpace {
  std::filesystem::path reachable_from;
  std::vector<std::string> keep;  ///< "(in hand air)" or "(not (in hand air))"
  std::filesystem::path order;    ///< empty: sorted
};

/// Which of the teacher's skills performs an operator, and with which of its arguments
/// (scenario file `teacher`; the skills are sim/teaching's, scenarios/README.md lists them).
struct SkillUse {
  std::string op;     ///< the domain's operator
  std::string skill;  ///< e.g. "grasp-from-above"
  int object = 1;     ///< 1-based argument the hand takes, sets down or pours from
  int target = 0;     ///< 1-based argument it goes onto (set-downs) or into (pour); 0: none
  std::string grip;   ///< grasp-from-above: where the pads close ("rim", "bottom", "over-neck")
  std::string rest;   ///< set-down-from-above: how it comes to rest ("on-rim", "over-neck")
  bool upright = true;       ///< set-down-by-side: the vessel ends upright (false: upside down)
  bool lift_clear = false;   ///< grasp-from-above: lifted slowly off what it rests on first
  int line = 0;              ///< of the scenario file, for messages
};

/// A whole scenario, paths resolved to absolute ones.
struct ScenarioSpec {
  std::string file;  ///< the scenario file itself, for messages
  std::string task;
  std::filesystem::path scene;
  std::filesystem::path domain;
  std::filesystem::path goal;
  std::vector<std::string> table_parts;  ///< PDDL names = scene body names
  std::vector<ScenarioObject> objects;
  std::string water_container;  ///< body whose cavity the water starts in ("" when no water)
  predicates::Vocabulary vocabulary;
  predicates::Tolerances tolerances;
  Randomisation randomisation;
  ContextKeying keying;
  InitialStateSpace state_space;
  /// The teacher's skill per operator (empty: the scenario has no teacher; demonstrations
  /// then cannot be asked for).
  std::vector<SkillUse> teacher_skills;
  /// The task's initial states, enumerated from `state_space` when the file is loaded.
  std::vector<statespace::SymbolicState> initial_states;
  /// What the domain and the goal's problem text were read with but should declare
  /// ("file:line:col: warning: ..."), for the commands to show once.
  std::vector<std::string> pddl_warnings;

  /// The object of a PDDL name. @throws ScenarioError naming the file when unknown.
  [[nodiscard]] const ScenarioObject& object(const std::string& name) const;
  /// The object of a PDDL name, or nullptr (a table part, the hand, air).
  [[nodiscard]] const ScenarioObject* find_object(const std::string& name) const;
  /// The skill declared for `op`, or nullptr.
  [[nodiscard]] const SkillUse* skill_for(const std::string& op) const;
  /// The goal section text, "(:goal ...)".
  [[nodiscard]] std::string goal_text() const;
};

/// Loads and checks a scenario file; relative paths in it are resolved against `data_dir`.
/// Checks that the goal parses against the domain with the scenario's objects, so a goal that
/// mentions a missing object is reported here. @throws ScenarioError.
[[nodiscard]] ScenarioSpec load_scenario(const std::filesystem::path& file, const std::filesystem::path& data_dir);

/// scenarios/<task>/scenario.yaml under `data_dir`.
[[nodiscard]] ScenarioSpec load_task_scenario(const std::string& task, const std::filesystem::path& data_dir);

/// A PDDL problem text for the given true atoms (sorted or not), with the scenario's objects
/// and goal.
[[nodiscard]] std::string problem_text(const ScenarioSpec& spec, const std::vector<std::string>& atoms,
                                       const std::string& name);

}  // namespace octamp::scenario
