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
  /// A keying of one's own instead of `mode` (its name is the report's mode).
  execution::CustomKeying keying;
  int max_replans = 3;
  double settle_time = 0.4;  ///< s the scene rests after an action before its predicates are read
  /// When an empty-handed arm returns to its rest posture in joint space before an action (when
  /// that path is free). Always: every empty-handed demonstration and every replay of it begin
  /// from the same joints, so the redundant arm takes the same branch in both.
  Robot::RestReturn return_to_rest = Robot::RestReturn::Always;
  /// An action the teacher was asked for and could not perform is stored as refused with the
  /// state it was asked in (SchemaDatabase::refuse), and plans avoid it wherever the table is
  /// laid out so (execution::refusal_layout). false: the paper's loop.
  bool avoid_refused = true;
  /// A stored schema whose replay failed is not replayed again while a teacher is there: the
  /// next time its context comes, the teacher is asked, and a demonstration that succeeds
  /// replaces it. false: a stored schema is replayed however it fared (the paper's loop).
  bool redemonstrate_failed = true;
  /// While a teacher is there, a stored empty-handed motion (a pick) is first rehearsed in the
  /// scene as it stands; when that presses the hand or the arm into something on its way to the
  /// grasp, or the arm's links into something as it lifts (more than
  /// PlayerConfig::decline_struck_clearance), the teacher is asked instead: the context does not
  /// say where the other objects stand. Without a teacher the stored motion is played as it is.
  bool ask_when_struck = true;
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

  /// What one problem's execution uses of the loop (solve() hands it to the problem's run).
  struct Parts {
    const TaskScene& scene;
    schemadb::SchemaDatabase& database;
    TeachingOracle* teacher;
    const LoopConfig& config;
    const execution::ContextKeyer& keyer;
    const execution::TaskPlanner& planner;
    const demonstration::Segmenter& segmenter;
  };

 private:
  const TaskScene* scene_;
  schemadb::SchemaDatabase* database_;
  TeachingOracle* teacher_;
  LoopConfig config_;
  execution::ContextKeyer keyer_;
  execution::TaskPlanner planner_;
  demonstration::Segmenter segmenter_;
};

}  // namespace octamp::sim
