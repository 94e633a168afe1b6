#pragma once
// The machine running (paper Fig. 1): a seeded random scenario realised in MuJoCo, planned
// from the state read off the physics, and executed step by step through action contexts.
// A known context runs its stored schema; an unknown one asks the teacher (when there is one)
// to demonstrate the action, which moves the scene on, and learns a schema from what the robot
// recorded. After every action the predicates of the settled scene are compared with the
// operator's effects; a mismatch or a controller verdict is a failure with its physical cause,
// and the loop replans from the observed state.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/demonstration/segmenter.hpp"
#include "core/execution/context_keyer.hpp"
#include "core/execution/execution_report.hpp"
#include "core/execution/task_planner.hpp"
#include "core/schema/schema_builder.hpp"
#include "core/schemadb/schema_database.hpp"
#include "core/statespace/initial_states.hpp"
#include "sim/execution/perturbation.hpp"
#include "sim/execution/schema_player.hpp"
#include "sim/teaching/teaching_oracle.hpp"

namespace octamp::sim {

/// A context the database does not hold, met with the teacher switched off.
class MissingDemonstration : public std::runtime_error {
 public:
  /// `after` names the failure whose replan led to this context, when there was one.
  MissingDemonstration(const std::string& key, int step, const std::string& after = "")
      : std::runtime_error("no schema stored for action context '" + key + "' (plan step " + std::to_string(step) +
                           ") and the teacher is off" + (after.empty() ? "" : "; it comes after a replan following: " + after)),
        key_(key) {}
  [[nodiscard]] const std::string& key() const noexcept { return key_; }

 private:
  std::string key_;
};

/// Settings of the loop.
struct LoopConfig {
  schema::KeyKind mode = schema::KeyKind::Context;
  int max_replans = 3;
  double settle_time = 0.4;  ///< s the scene rests after an action before its predicates are read
  /// When an empty-handed arm first returns to its rest posture in joint space before an action
  /// (when that path is free), as a Robot::RestReturn: 0 never (it starts as it is), 1 with its
  /// shoulder bent back, 2 also with its wrist flipped, 3 whenever it is off the rest posture.
  /// At 3 every empty-handed demonstration and every replay of it begin from the same joints, so
  /// the redundant arm takes the same branch in both. Measured over the six pouring sequences
  /// (docs/execution.md, sessions 14 and 16).
  double return_to_rest = 3.0;
  /// Non-zero: an action the teacher was asked for and could not perform is stored as refused
  /// with the state it was asked in (SchemaDatabase::refuse), and every plan, in this problem and
  /// later ones, avoids it wherever the table is laid out so (execution::refusal_layout);
  /// 0: refusals are neither stored nor used (the paper's loop).
  double avoid_refused = 1.0;
  /// Non-zero: a stored schema whose replay failed is not replayed again while a teacher is
  /// there; the next time its context comes, the teacher is asked, and a demonstration that
  /// succeeds replaces it. 0: a stored schema is replayed however it fared (the paper's loop).
  double redemonstrate_failed = 1.0;
  /// Non-zero: while a teacher is there, a stored motion whose kinematic rehearsal reaches in no
  /// way (SchemaPlayer::play, decline_unreachable) is not played; the teacher is asked, and a
  /// demonstration that succeeds replaces it. 0 (the default): it is played, and the physics says
  /// how far it gets. Measured on the six pouring sequences with refusals and re-demonstration
  /// on: 147/180 plans without failure against 151, 48 failures against 53, 163 solved against
  /// 160; of about 25 motions declined, the teacher failed 7 (docs/execution.md, session 15).
  double ask_when_unreachable = 0.0;
  /// Non-zero (the default): while a teacher is there, a stored empty-handed motion (a pick) is
  /// first rehearsed in the scene as it stands, and when that presses the hand or the arm into
  /// something on its way to the grasp, or the arm's links into something as it lifts (more
  /// than PlayerConfig::decline_struck_clearance of overlap), it is not played; the teacher is
  /// asked, and a demonstration that succeeds replaces it. The context does not say where the
  /// other objects stand: a side pick learned with its corridor free was replayed with the other
  /// cup where the wrist goes as the hand closes and rises (2 first failures of six 30-problem
  /// pouring sequences, 96-174 N). Measured on those sequences: AC 172/180 plans without
  /// failure against 170, 14 failures against 15; the stacking batch unchanged (533
  /// demonstrations; the lifted box's own brushes are not counted). 0: the stored motion is
  /// played, and the physics says what happens. Without a teacher it is played either way, and
  /// not rehearsed so. docs/execution.md, session 19.
  double ask_when_struck = 1.0;
  demonstration::SegmenterConfig segmenter;
  schema::GroundingOptions grounding;
  PlayerConfig player;
};

/// Per step observer: world after the action, the record of it. For snapshots and logs.
using StepObserver = std::function<void(const World&, const execution::ActionRecord&)>;
/// What a physics-step observer sees after every mj_step of the robot's (teacher and stored
/// motions alike): the world, the robot (its arm's target), and the action the loop is on.
struct PhysicsMoment {
  const World& world;
  const Robot& robot;
  int plan = 0;             ///< plan index (0: the first plan, then one per replan)
  int step = -1;            ///< step in that plan; -1 before the first action
  std::string_view action;  ///< "(pick-side whitec tablem)", empty before the first action
  bool demonstrated = false;  ///< the teacher is performing it (false: a stored schema)
};
/// Per physics step observer, for frame sequences and motion traces; it may only read.
using PhysicsObserver = std::function<void(const PhysicsMoment&)>;

/// Solves seeded problems of one scenario against one schema database.
class ExecutionLoop {
 public:
  /// `teacher` may be null: a miss then throws MissingDemonstration.
  ExecutionLoop(const TaskScene& scene, schemadb::SchemaDatabase& database, TeachingOracle* teacher,
                LoopConfig config = {});

  /// Realises the scenario of `seed`, plans and executes it. `pushes` are applied as events.
  /// @throws MissingDemonstration (teacher off), scenario::ScenarioError for an unknown object in
  /// a push, DivergenceError when the physics diverges, SchemaDatabaseError on storage faults.
  execution::ProblemReport solve(std::uint64_t seed, const std::vector<Perturbation>& pushes = {},
                                 const StepObserver& observer = {}, const PhysicsObserver& physics_observer = {});

 private:
  const TaskScene* scene_;
  schemadb::SchemaDatabase* database_;
  TeachingOracle* teacher_;
  LoopConfig config_;
  execution::ContextKeyer keyer_;
  execution::TaskPlanner planner_;
  demonstration::Segmenter segmenter_;
  std::vector<statespace::SymbolicState> states_;  ///< the task's initial states, drawn from by seed
};

}  // namespace octamp::sim
