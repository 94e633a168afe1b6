#pragma once
// Runs a stored, grounded schema on the robot (paper Sec. III-C): traverses it once per
// control step (emphasis, preemption when the target is lost or out of reach), and for each
// active leaf generates the leaf's trajectory from the hand's pose with the target's *current*
// frame, follows it with the Cartesian controller, and issues the leaf's gripper command when
// the motion ends. Uses only the schema and the scene: no teacher code.

#include <functional>
#include <optional>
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
  double frame_turn = 0.0;       ///< rad the target's frame was turned by (max_frame_turn)
  bool other_way_round = false;  ///< a half turn of the wrist was played the other way round
  bool fingers_rolled = false;   ///< an empty-handed motion was played with the fingers the other way up
  /// not played at all: its rehearsal in the scene struck something (play's decline_struck)
  bool declined = false;
};

/// When a stored motion reads its target's pose (a motion lives in its target's frame).
enum class TargetFollowing {
  /// once, as the schema starts: every segment's path comes from that pose (the releasers and
  /// the preemption still watch the target as it is)
  SchemaStart,
  SegmentStart,  ///< as each segment starts: an object moved mid-segment is met by the next one
  /// every control step: the running segment's path is carried along with the target's frame,
  /// the more the nearer its end (its start stays where the hand was), as a DMP's goal moved
  /// while it runs (paper Fig. 9)
  Continuous,
};

/// Limits of schema execution.
struct PlayerConfig {
  TargetFollowing follow_target = TargetFollowing::SegmentStart;
  /// s to come to rest at a leaf's final pose: the 20 s the teacher gives a hand whose turn
  /// takes the controller's joint-space detour (the teacher's usual 8 s cut short a stored
  /// transit over the two-cup stack that was still on its way)
  double settle_timeout = 20.0;
  double leaf_timeout = 30.0;   ///< s for one leaf, trajectory included
  double pass_distance = 0.02;  ///< m from a pass-through boundary at which the next segment starts
  double pass_angle = 0.25;     ///< rad, the same for the orientation
  /// Phase stopping (after Ijspeert et al., 2013): while the hand lags the stored path by more
  /// than this (m), the path's clock runs at threshold / lag, so the hand retraces the
  /// demonstrated shape instead of cutting across to where the clock has run on. 0 (the
  /// default): the clock never waits; where a replay fails, the arm leaves the path as its
  /// base joint swings round, it does not merely lag.
  double lag_distance = 0.0;
  double lag_angle = 0.0;  ///< rad, the same for the orientation (0: orientation lag ignored)
  /// Factor on the controller's Cartesian speed limits while a stored motion plays. The stored
  /// path runs faster than the arm's limits in places: the teacher's pace varies by up to 15 %
  /// above them, and a point-to-point (LDS) segment starts at its cap, 1.25 times the
  /// demonstrated peak speed. At the same limits a hand that fell behind never comes back,
  /// because each control step restarts the command from the reference; the hand then cuts
  /// across to a path that has run on. Above 1 the reference may go faster than the path to
  /// catch up; the joint speed limits stay. 1 is the arm's own limits; 2 replays best.
  double speed_headroom = 2.0;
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
  /// Such a segment stops where the held object comes to rest on something, within
  /// set_down_distance of its end, and the hand opens there, as a person lets go when they feel
  /// the object set down: the stored end is the demonstrating hand's, 2 mm over contact, and an
  /// object held a little lower would otherwise be pressed into its support by the arm's full
  /// stiffness. false: the segment is played to its end pose.
  bool let_go_on_contact = true;
  /// m/s: with let_go_on_contact, the hand's speed limit over the last set_down_distance of a
  /// set-down, so that it meets the support gently enough to feel it: at the controller's
  /// speed (0.13 m/s at 2 mm from the end pose) a cup met the bottle's mouth within one 5 ms
  /// physics step, before any feeling could stop the hand.
  double set_down_speed = 0.03;
  /// m of overlap with the scene a rehearsed configuration may have before it counts as a
  /// strike; 0 (the default): rehearsals are not checked against the scene. When > 0 the
  /// kinematic rehearsals also run MuJoCo's collision detection with the arm at the rehearsed
  /// reference (the objects where they stand, the held object carried) and, among the ways
  /// that reach, the first that presses the arm or the held object into nothing is played.
  /// Off by default: it costs several times a replay's rehearsal time for next to no change in
  /// outcome.
  double scene_check_clearance = 0.0;
  /// With the scene check on: an empty-handed motion to a target whose shape repeats under a
  /// turn about its vertical (boxes every 90 degrees, the containers every 30) whose rehearsal
  /// in the stored frame strikes is replayed in the nearest of the target's symmetric frames,
  /// up to this turn (rad), whose rehearsal is clear and reaches as well. 0 (the default): the
  /// stored frame always, since the turned pick goes through but the held motion after it,
  /// mapped through a grasp turned by 30-90 degrees, strikes or does not reach.
  double max_frame_turn = 0.0;
  /// Largest angle (rad) between the held object's axis in the hand now and in the
  /// demonstration at which a stored motion that turns the held object over (a segment rolling
  /// the hand by kHalfTurnRoll or more, as demonstrated) is still taken to apply. Beyond it the
  /// object is held the other way up: every way of mapping the stored turn through that grasp
  /// either ends with the object as it was (the hand path: its goal is where the hand already
  /// is) or winds the wrist past its limits (the object path), so the learner asks for a
  /// demonstration instead and keeps that one. Held so, no stored motion is replayed along the
  /// demonstrated hand path (GraspMapping::Hand), which would carry the object the other way up
  /// as well. pi or more: every stored motion applies, whatever the grasp, in every mapping.
  double turn_grasp_angle = 1.5707963267948966;
  /// An empty-handed motion with a segment that turns the hand by more than this (rad) is
  /// rehearsed, and when it does not reach as stored but does with the fingers the other way up
  /// (the whole path turned half a turn about the tool axis: the two fingers are alike, so the
  /// grasp closes on the same object the same way), it is played so. What it catches: a side
  /// pick demonstrated from a hand wound one way, replayed from one wound the other, runs A7
  /// into its limit where the teacher would have taken the fingers the other way up. Picks
  /// from above barely turn the hand and are not rehearsed. pi or more: never.
  double finger_roll_turn = 1.5707963267948966;
  /// A schema that stores its demonstration's frame yaw (schema::Schema::frame_yaw) is replayed
  /// in the target's symmetric frame nearest it, so a motion taught from one side of a box or
  /// cup replays from that side; false: in the one nearest the table's x axis (as schemata
  /// without a stored yaw always are).
  bool demonstration_frame = true;
  /// m of overlap that counts as a strike when an empty-handed stored motion (a pick) is
  /// rehearsed in the scene as it stands before it is played (0: not rehearsed so): on the way
  /// to the grasp whatever the hand or the arm presses into, from the grasp on what the arm's
  /// links do. With a teacher there and loop.ask_when_struck, a pick whose stored corridor now
  /// holds another object (the context does not say where the others stand) is asked for
  /// instead. 3 mm, as the scene check's (a pad may brush the object it closes on).
  double decline_struck_clearance = 0.003;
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
  /// With `decline_struck` (and PlayerConfig::decline_struck_clearance), an empty-handed motion
  /// whose rehearsal in the scene as it stands presses the arm into something is not played: the
  /// outcome is `declined`, and nothing has moved.
  PlayOutcome play(World& world, Robot& robot, const schema::Schema& schema, bool decline_struck = false) const;

  /// Whether what `schema` stores can say how to move what the hand holds now (see
  /// PlayerConfig::turn_grasp_angle); true for a schema learned empty-handed and for a hand
  /// that holds nothing. Reads the scene, moves nothing.
  [[nodiscard]] bool suitsPresentGrasp(const World& world, const Robot& robot, const schema::Schema& schema) const;

 private:
  // how the stored motion is replayed: mapped through the grasp the hand has now (identity: as
  // stored), and its half turns of the wrist the stored way round or the other
  struct ReplayWay {
    schema::GraspCorrection correction;
    bool other_way_round = false;
    bool fingers_rolled = false;
    bool empty_handed = false;  // nothing in the hand to map through: the motion as stored (turned, rolled)
  };
  ReplayWay chooseWay(World& world, Robot& robot, const schema::Schema& schema) const;
  // the yaw (world) the target's frame is taken nearest to (see demonstration_frame)
  [[nodiscard]] std::optional<double> frameReference(const World& world, const schema::Schema& schema) const;
  // the held object's axis in the hand now more than turn_grasp_angle off the demonstration's
  bool heldTheOtherWayUp(const schema::HeldGrasp& demonstrated, const Pose& hand_T_object_now) const;
  // an empty-handed motion as stored or with the fingers the other way up (see finger_roll_turn)
  ReplayWay chooseFingerRoll(World& world, Robot& robot, const schema::Schema& schema, const Pose& frame_turn) const;
  // the scene an empty-handed motion onto `target` is rehearsed in: the other objects and the
  // table's parts are obstacles, the target too until the hand closes on it
  [[nodiscard]] RehearsalScene emptyHandedScene(const World& world, const std::string& target, double clearance) const;
  // an empty-handed motion rehearsed in `check` from the hand as it is, replayed the way `way`
  // (a frame turn, a finger roll) says
  RehearsalResult rehearseInScene(World& world, Robot& robot, const schema::Schema& schema,
                                  const schema::GraspCorrection& way, RehearsalScene check, double give_up_at) const;
  // the turn of the target's symmetric frame an empty-handed motion is replayed in (identity: as
  // stored; see max_frame_turn)
  Pose chooseFrameTurn(World& world, Robot& robot, const schema::Schema& schema) const;
  // what an empty-handed motion played the way `way` would strike in the scene as it stands (see
  // decline_struck_clearance), or nothing
  std::optional<RehearsalStrike> strikeOnTheStoredWay(World& world, Robot& robot, const schema::Schema& schema,
                                                      const schema::GraspCorrection& way) const;

  const TaskScene* scene_;
  PlayerConfig config_;
};

}  // namespace octamp::sim
