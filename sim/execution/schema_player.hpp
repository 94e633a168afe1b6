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
  /// s to come to rest at a leaf's final pose: the 20 s the teacher gives a hand whose turn
  /// takes the controller's joint-space detour (8 s, the teacher's usual limit, cut a stored
  /// transit over the two-cup stack that was still on its way: pouring seed 3 problem 12,
  /// reached after 18 s with 20 s allowed)
  double settle_timeout = 20.0;
  double leaf_timeout = 30.0;   ///< s for one leaf, trajectory included
  double pass_distance = 0.02;  ///< m from a pass-through boundary at which the next segment starts
  double pass_angle = 0.25;     ///< rad, the same for the orientation
  /// How a schema learned with an object in the hand may be mapped through the present grasp,
  /// in order of preference: the first whose kinematic rehearsal reaches every segment's end is
  /// played (else the one that comes nearest). One entry: that one, unrehearsed unless it
  /// turns the hand by a half turn (see other_way_round).
  std::vector<schema::GraspMapping> grasp_mappings{schema::GraspMapping::Hand, schema::GraspMapping::TurnedObject,
                                                   schema::GraspMapping::Object};
  /// IK residual (m + 0.1 m/rad) below which a rehearsed segment end counts as reached.
  double rehearsal_tolerance = 1e-3;
  /// When no mapping's rehearsal gets through, rehearse again the mappings whose motion turns
  /// the hand by a half turn (kHalfTurnRoll or more) about its tool axis in one segment, with
  /// that turn going the other way round to the same end (motion::roll_the_other_way).
  bool other_way_round = true;
  /// m: a segment that ends in letting go, held back from its end pose by less than this
  /// while the held object rests on something, has set the object down (the hand opens there).
  double set_down_distance = 0.02;
};

/// Plays grounded schemata in one World.
class SchemaPlayer {
 public:
  /// Roll about the tool axis within one segment from which a replay may turn the other way
  /// round, rad (0.75 pi: a half turn, with room for a fitted primitive's shortfall; a
  /// segment with a quarter turn is left alone, as turning it three quarters would be no help).
  static constexpr double kHalfTurnRoll = 2.35;

  SchemaPlayer(const TaskScene& scene, PlayerConfig config = {}) : scene_(&scene), config_(config) {}

  /// Executes `schema`, whose target is `schema.root.object`, to its end or its first failure.
  PlayOutcome play(World& world, Robot& robot, const schema::Schema& schema) const;

 private:
  // how the stored motion is replayed: mapped through the grasp the hand has now (identity: as
  // stored), and its half turns of the wrist the stored way round or the other
  struct ReplayWay {
    schema::GraspCorrection correction;
    bool other_way_round = false;
  };
  ReplayWay chooseWay(World& world, Robot& robot, const schema::Schema& schema) const;

  const TaskScene* scene_;
  PlayerConfig config_;
};

}  // namespace octamp::sim
