#pragma once
// Runs a stored, grounded schema on the robot (paper Sec. III-C): traverses it once per
// control step (emphasis, preemption when the target is lost or out of reach), and for each
// active leaf generates the leaf's trajectory from the hand's pose with the target's *current*
// frame, follows it with the Cartesian controller, and issues the leaf's gripper command when
// the motion ends. Uses only the schema and the scene: no teacher code.

#include <functional>
#include <string>
#include <vector>

#include "core/execution/execution_report.hpp"
#include "core/schema/behaviour.hpp"
#include "sim/control/robot.hpp"
#include "sim/scenario/task_scene.hpp"

namespace octamp::sim {

/// How a schema was run; `failure` holds the controller's or the schema's verdict.
struct PlayOutcome {
  bool completed = false;
  std::string failure;
  execution::GroundingTimings timings;
};

/// Limits of schema execution.
struct PlayerConfig {
  double settle_timeout = 8.0;  ///< s to come to rest at a leaf's final pose (the teacher's limit per motion)
  double leaf_timeout = 30.0;   ///< s for one leaf, trajectory included
  double pass_distance = 0.02;  ///< m from a pass-through boundary at which the next segment starts
  double pass_angle = 0.25;     ///< rad, the same for the orientation
  /// How a schema learned with an object in the hand may be mapped through the present grasp,
  /// in order of preference: the first whose kinematic rehearsal reaches every segment's end is
  /// played (else the one that comes nearest). One entry: that one, unrehearsed.
  std::vector<schema::GraspMapping> grasp_mappings{schema::GraspMapping::Hand, schema::GraspMapping::TurnedObject,
                                                   schema::GraspMapping::Object};
  /// IK residual (m + 0.1 m/rad) below which a rehearsed segment end counts as reached.
  double rehearsal_tolerance = 1e-3;
};

/// Plays grounded schemata in one World.
class SchemaPlayer {
 public:
  SchemaPlayer(const TaskScene& scene, PlayerConfig config = {}) : scene_(&scene), config_(config) {}

  /// Executes `schema`, whose target is `schema.root.object`, to its end or its first failure.
  PlayOutcome play(World& world, Robot& robot, const schema::Schema& schema) const;

 private:
  // how the stored motion is mapped through the grasp the hand has now (identity: as stored)
  schema::GraspCorrection chooseCorrection(World& world, Robot& robot, const schema::Schema& schema) const;

  const TaskScene* scene_;
  PlayerConfig config_;
};

}  // namespace octamp::sim
