#include "sim/execution/schema_player.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <chrono>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

#include "core/profiling/time_ledger.hpp"
#include "core/motion/roll_reversal.hpp"
#include "core/schema/schema_traversal.hpp"
#include "sim/grasp/held_object.hpp"
#include "sim/scenario/target_frame.hpp"

namespace octamp::sim {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

/// The paths a schema's segments take from `hand` in `frame` (base frame), each from the end of
/// the one before, with the gripper command each ends in: what a rehearsal replays.
struct SegmentPath {
  motion::Trajectory path;
  motion::GripperCommand at_end = motion::GripperCommand::None;
};
std::vector<SegmentPath> segmentPaths(const schema::Schema& schema, Pose hand, const Pose& frame, double dt) {
  std::vector<SegmentPath> out;
  for (const schema::Behaviour* leaf : schema.leaves()) {
    if (!leaf->primitive) break;
    motion::Trajectory path = leaf->primitive->generate_in_world(hand, frame, dt);
    if (path.empty()) continue;
    hand = path.back().pose;
    out.push_back({std::move(path), leaf->gripper_at_end});
  }
  return out;
}

/// A turn by `angle` about the z axis of the frame it multiplies (a target's vertical, a tool axis).
Pose turnAboutZ(double angle) {
  return Pose{Eigen::Vector3d::Zero(), Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()))};
}

/// Appends a segment's path to a rehearsal: the controller's world targets `base * P(t) * grasp`,
/// one per control step, the last a stop (where the rehearsal settles and checks the residual).
void appendRehearsal(const motion::Trajectory& path, const Pose& base, const Pose& grasp, std::vector<Pose>& targets,
                     std::vector<bool>& stops) {
  for (const auto& point : path) {
    targets.push_back(base * point.pose * grasp);
    stops.push_back(false);
  }
  stops.back() = true;
}

/// The path's pose at fractional sample `at` (positions lerped, orientations slerped).
Pose poseAt(const motion::Trajectory& path, double at) {
  const std::size_t i = static_cast<std::size_t>(at);
  if (i + 1 >= path.size()) return path.back().pose;
  const double f = at - static_cast<double>(i);
  if (f <= 0.0) return path[i].pose;
  const Pose& a = path[i].pose;
  const Pose& b = path[i + 1].pose;
  return Pose{a.position + f * (b.position - a.position), a.orientation.slerp(f, b.orientation)};
}

}  // namespace

// A turn-over is learned for the way up the teacher held the object: with the fingers the other
// way up, the demonstrated hand path ends where the hand already is (the object is left as it
// was, after a turn there and back), and the object path needs the wrist a further half turn
// round. Whether the stored motion turns the object over is read from the demonstration itself:
// its primitives run from the hand where the demonstration's stood, in the target's frame now.
std::optional<double> SchemaPlayer::frameReference(const World& world, const schema::Schema& schema) const {
  return config_.demonstration_frame ? worldYaw(world, schema.frame_yaw) : std::nullopt;
}

bool SchemaPlayer::heldTheOtherWayUp(const schema::HeldGrasp& demonstrated, const Pose& hand_T_object_now) const {
  const Eigen::Vector3d axis_then = demonstrated.hand_T_object.orientation * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d axis_now = hand_T_object_now.orientation * Eigen::Vector3d::UnitZ();
  return config_.turn_grasp_angle < std::numbers::pi &&
         std::acos(std::clamp(axis_then.dot(axis_now), -1.0, 1.0)) > config_.turn_grasp_angle;
}

bool SchemaPlayer::suitsPresentGrasp(const World& world, const Robot& robot, const schema::Schema& schema) const {
  if (!schema.held || config_.turn_grasp_angle >= std::numbers::pi) return true;
  const std::string& target = schema.root.object;
  const std::optional<PresentGrasp> now = presentGrasp(*scene_, robot, world, target, frameReference(world, schema));
  if (!now) return true;
  if (!heldTheOtherWayUp(*schema.held, now->hand_T_object)) return true;
  const Pose frame = robotBase(world).inverse() * targetFrame(*scene_, world, target, frameReference(world, schema));
  const Pose hand_then = frame * schema.held->target_T_object * schema.held->hand_T_object.inverse();
  for (const SegmentPath& s : segmentPaths(schema, hand_then, frame, world.model().timestep()))
    if (std::abs(motion::total_roll(s.path)) >= kHalfTurnRoll) return false;
  return true;
}

// The ways differ in where they take the arm: the demonstrated hand path from another grasp
// swings the object round its axis, the object path from another side may wind the wrist past
// its limit, and a half turn of the wrist the stored way round may run A7 into its limit where
// the other way round does not. The robot rehearses each on its own reference (kinematics
// only) and plays the first that reaches every segment's end, the stored way round first.
SchemaPlayer::ReplayWay SchemaPlayer::chooseWay(World& world, Robot& robot, const schema::Schema& schema) const {
  const std::string& target = schema.root.object;
  const std::optional<PresentGrasp> now = schema.held ? presentGrasp(*scene_, robot, world, target, frameReference(world, schema)) : std::nullopt;
  // empty-handed, or nothing in the hand to map through: the motion as stored, in the target's
  // symmetric frame that leaves its way clear (or with the fingers the other way up, below)
  if (!now) {
    ReplayWay way = chooseFingerRoll(world, robot, schema, chooseFrameTurn(world, robot, schema));
    way.empty_handed = true;
    return way;
  }
  const auto correction = [&](schema::GraspMapping m) {
    return schema::grasp_correction(*schema.held, now->hand_T_object, now->target_T_object, now->yaw_symmetry, m);
  };
  // held as demonstrated (to 1 cm and 6 degrees): every mapping is the stored motion, and only
  // the way round of a half turn is left to choose
  const schema::GraspCorrection turned = correction(schema::GraspMapping::TurnedObject);
  const bool as_demonstrated = turned.grasp.position.norm() < 0.01 &&
                               turned.grasp.orientation.angularDistance(Eigen::Quaterniond::Identity()) < 0.1 &&
                               turned.turn.orientation.angularDistance(Eigen::Quaterniond::Identity()) < 0.1;
  std::vector<schema::GraspCorrection> candidates;
  if (as_demonstrated) candidates.emplace_back();
  else
    for (const schema::GraspMapping mapping : config_.grasp_mappings) {
      // held the other way up (the fingers rolled half a turn against the demonstration's), the
      // demonstrated hand path carries the object the other way up too: a bottle set down that
      // way lands on its mouth
      if (mapping == schema::GraspMapping::Hand && heldTheOtherWayUp(*schema.held, now->hand_T_object)) continue;
      candidates.push_back(correction(mapping));
    }
  if (candidates.empty()) candidates.push_back(correction(schema::GraspMapping::Hand));

  const double dt = world.model().timestep();
  const Pose base = robotBase(world);
  const Pose base_inv = base.inverse();
  // the segments' paths from the hand as it is now, each from the end of the one before
  const auto paths = [&](const schema::GraspCorrection& c) {
    std::vector<motion::Trajectory> out;
    for (SegmentPath& s : segmentPaths(schema, base_inv * robot.arm().tcpPose(world) * c.grasp.inverse(),
                                       base_inv * targetFrame(*scene_, world, target, frameReference(world, schema)) * c.turn, dt))
      out.push_back(std::move(s.path));
    return out;
  };
  // at the control step: a coarser reference's larger IK steps get through turns the
  // controller then does not (a turned cup swings into the bottle)
  // a candidate is dropped at the first stop where it is already no better than the best so
  // far: the choice is the one the whole rehearsals give, found in fewer IK steps
  // With the scene check (PlayerConfig::scene_check_clearance) the ways are also checked against
  // the scene, the held object carried: where one way swings the arm or the object into a
  // neighbour and another does not, the clear one is played. A way that strikes is still played
  // when every way does, as without the check: the physics then says what happens.
  RehearsalScene check;
  if (config_.scene_check_clearance > 0.0) {
    check.world = &world;
    check.clearance = config_.scene_check_clearance;
    check.grasped = scene_->objectBody(heldObject(*scene_, robot, world, target));
    check.carried = true;
    for (const auto& o : scene_->spec().objects)
      if (o.name != target && scene_->objectBody(o.name) != check.grasped)
        check.obstacles.push_back(scene_->objectBody(o.name));
    for (const auto& p : scene_->spec().table_parts)
      if (p != target) check.obstacles.push_back(scene_->partBody(p));
  }
  ReplayWay best{};
  double best_left = std::numeric_limits<double>::infinity();
  std::optional<ReplayWay> first_reached;  // the way played before the scene was checked
  const auto rehearse = [&](const std::vector<motion::Trajectory>& segments, const schema::GraspCorrection& c,
                            bool other_way_round) {
    std::vector<Pose> targets;
    std::vector<bool> stops;
    for (const motion::Trajectory& stored : segments)
      appendRehearsal(other_way_round ? motion::roll_the_other_way(stored, kHalfTurnRoll) : stored, base, c.grasp,
                      targets, stops);
    if (targets.empty()) return RehearsalResult{};
    // a way no nearer than the best so far can only be played if it reaches and is clear (without
    // the scene check the first that reaches is played, so that bound is the best so far)
    const double give_up_at = std::max(best_left, config_.rehearsal_tolerance);
    if (config_.scene_check_clearance <= 0.0) return RehearsalResult{robot.arm().rehearse(targets, stops, dt, 0.5, give_up_at), {}};
    return robot.arm().rehearse(targets, stops, dt, 0.5, check, give_up_at);
  };
  // the first way that reaches and is clear is played; the others are kept in mind
  const auto weigh = [&](const RehearsalResult& r, const ReplayWay& way) {
    if (r.residual < best_left) {
      best_left = r.residual;
      best = way;
    }
    const bool reached = r.residual < config_.rehearsal_tolerance;
    if (reached && !first_reached) first_reached = way;
    return reached && !r.strike;
  };
  const auto half_turns = [](const std::vector<motion::Trajectory>& segments) {
    return std::any_of(segments.begin(), segments.end(),
                       [](const motion::Trajectory& t) { return std::abs(motion::total_roll(t)) >= kHalfTurnRoll; });
  };
  std::vector<std::pair<schema::GraspCorrection, std::vector<motion::Trajectory>>> half_turning;
  for (const schema::GraspCorrection& c : candidates) {
    std::vector<motion::Trajectory> segments = paths(c);
    const bool turning = config_.other_way_round && half_turns(segments);
    // one way and nothing to turn the other way round: nothing to choose, nothing to rehearse
    if (candidates.size() == 1 && !turning) return {c, false};
    if (weigh(rehearse(segments, c, false), {c, false})) return {c, false};
    if (turning) half_turning.emplace_back(c, std::move(segments));
  }
  for (const auto& [c, segments] : half_turning)
    if (weigh(rehearse(segments, c, true), {c, true})) return {c, true};
  if (first_reached) return *first_reached;
  return best;
}

SchemaPlayer::ReplayWay SchemaPlayer::chooseFingerRoll(World& world, Robot& robot, const schema::Schema& schema,
                                                       const Pose& frame_turn) const {
  const schema::GraspCorrection as_stored{.turn = frame_turn, .grasp = Pose{}};
  if (config_.finger_roll_turn >= std::numbers::pi) return {as_stored, false};
  // only a hand that holds nothing may swap its fingers: a schema learned without a grasp on
  // record may still start with something in the hand, which the roll would turn over
  if (robot.gripper().graspedBody(world) >= 0 || !heldObject(*scene_, robot, world, schema.root.object).empty())
    return {as_stored, false};
  const double dt = world.model().timestep();
  const Pose base = robotBase(world);
  const Pose base_inv = base.inverse();
  const auto paths = [&](const schema::GraspCorrection& c) {
    return segmentPaths(schema, base_inv * robot.arm().tcpPose(world) * c.grasp.inverse(),
                        base_inv * targetFrame(*scene_, world, schema.root.object, frameReference(world, schema)) * c.turn, dt);
  };
  const auto reaches = [&](const std::vector<SegmentPath>& segments, const schema::GraspCorrection& c) {
    std::vector<Pose> targets;
    std::vector<bool> stops;
    for (const SegmentPath& s : segments) appendRehearsal(s.path, base, c.grasp, targets, stops);
    if (targets.empty()) return true;
    return robot.arm().rehearse(targets, stops, dt, 0.5, config_.rehearsal_tolerance) < config_.rehearsal_tolerance;
  };
  const auto largestTurn = [](const std::vector<SegmentPath>& segments) {
    double turn = 0.0;
    for (const SegmentPath& s : segments)
      turn = std::max(turn, s.path.front().pose.orientation.angularDistance(s.path.back().pose.orientation));
    return turn;
  };
  const std::vector<SegmentPath> stored = paths(as_stored);
  const double turn = largestTurn(stored);
  if (turn <= config_.finger_roll_turn || stored.empty()) return {as_stored, false};
  const schema::GraspCorrection rolled{.turn = frame_turn, .grasp = turnAboutZ(std::numbers::pi)};
  // A hand that ends pointing down closes on the object along its axis, so with the fingers the
  // other way up it holds the object as stored, turned about its own axis: the way that turns
  // the wrist less is taken, as the teacher takes the facing that leaves A7 the most travel
  // (a pick that winds A7 near its limit leaves too little for the placement after it). A side
  // grasp held the other way up carries the object upside down in the hand, so there the stored
  // way stays first.
  const std::vector<SegmentPath> turned = paths(rolled);
  // each way rehearsed at most once
  std::optional<bool> rolled_reaches;
  const auto rolledReaches = [&] {
    if (!rolled_reaches) rolled_reaches = reaches(turned, rolled);
    return *rolled_reaches;
  };
  const Eigen::Vector3d tool_at_end = base.orientation * stored.back().path.back().pose.orientation * Eigen::Vector3d::UnitZ();
  if (tool_at_end.z() < -0.9 && largestTurn(turned) < turn && rolledReaches()) return {rolled, false, true};
  if (reaches(stored, as_stored)) return {as_stored, false};
  if (rolledReaches()) return {rolled, false, true};
  return {as_stored, false, false, true};
}

RehearsalScene SchemaPlayer::emptyHandedScene(const World& world, const std::string& target, double clearance) const {
  RehearsalScene check;
  check.world = &world;
  check.clearance = clearance;
  check.grasped = scene_->objectBody(target);
  for (const auto& o : scene_->spec().objects)
    if (o.name != target) check.obstacles.push_back(scene_->objectBody(o.name));
  for (const auto& p : scene_->spec().table_parts) check.obstacles.push_back(scene_->partBody(p));
  return check;
}

RehearsalResult SchemaPlayer::rehearseInScene(World& world, Robot& robot, const schema::Schema& schema,
                                              const schema::GraspCorrection& way, RehearsalScene check,
                                              double give_up_at) const {
  const double dt = world.model().timestep();
  const Pose base = robotBase(world);
  const Pose base_inv = base.inverse();
  const Pose hand_now = base_inv * robot.arm().tcpPose(world) * way.grasp.inverse();
  const Pose frame_now =
      base_inv * targetFrame(*scene_, world, schema.root.object, frameReference(world, schema)) * way.turn;
  std::vector<Pose> targets;
  std::vector<bool> stops;
  check.grasped_at = std::numeric_limits<std::size_t>::max();
  for (const SegmentPath& s : segmentPaths(schema, hand_now, frame_now, dt)) {
    appendRehearsal(s.path, base, way.grasp, targets, stops);
    if (s.at_end == motion::GripperCommand::Close && check.grasped_at == std::numeric_limits<std::size_t>::max())
      check.grasped_at = targets.size() - 1;
  }
  if (targets.empty()) return RehearsalResult{};
  return robot.arm().rehearse(targets, stops, dt, 0.5, check, give_up_at);
}

// A stored empty-handed motion is expressed in the target's frame, and for a target that looks
// the same turned by its symmetry that frame is a choice (target_frame.hpp takes the turn
// nearest the demonstration's yaw, or the table's x axis). What the teacher meant by its
// approach is a corridor free of neighbours and a posture the arm can reach; the stored frame
// keeps both only where the neighbours stand as they did. So the robot (with the scene check and
// PlayerConfig::max_frame_turn, both off by default) rehearses the motion in the stored frame
// and, when that presses the arm into something, in the nearest turned frames, and plays the
// first that is clear and reaches: a side pick learned from the left where a cup now stands
// comes in from where none does. A frame turn is no rotation of the target's shape, so the pick
// still closes on the same object; but the grasp is turned with it, and the held motion that
// follows, mapped through it, may then strike or not reach.
Pose SchemaPlayer::chooseFrameTurn(World& world, Robot& robot, const schema::Schema& schema) const {
  const std::string& target = schema.root.object;
  // a table part has no symmetric frames
  const scenario::ScenarioObject* object = scene_->spec().find_object(target);
  if (config_.max_frame_turn <= 0.0 || config_.scene_check_clearance <= 0.0 || !object) return {};
  const double symmetry = yawSymmetry(object->type);
  const RehearsalScene check = emptyHandedScene(world, target, config_.scene_check_clearance);
  // The stored frame unless its way strikes something: the grasp a motion ends in was chosen by
  // the teacher for what follows (a bottle held facing the cup it pours into), and a turned
  // grasp that merely reaches a little better leaves the next, held motion out of reach.
  const RehearsalResult stored = rehearseInScene(world, robot, schema, {}, check, std::numeric_limits<double>::infinity());
  if (!stored.strike) return {};
  // a turned frame must reach as the controller counts a pose reached (its residual in the
  // rehearsal's m + 0.1 m/rad), or as well as the stored one
  const ControllerConfig& arm = robot.arm().config();
  const double good_enough = std::max(arm.position_tolerance + 0.1 * arm.orientation_tolerance, stored.residual);
  for (int k = 1; k * symmetry <= config_.max_frame_turn + 1e-9; ++k)
    for (const double sign : {1.0, -1.0}) {
      const Pose turn = turnAboutZ(sign * k * symmetry);
      const RehearsalResult r = rehearseInScene(world, robot, schema, {.turn = turn, .grasp = Pose{}}, check, good_enough + 1e-12);
      if (!r.strike && r.residual <= good_enough) return turn;
    }
  return {};
}

// What counts: on the way to the grasp, whatever the hand or the arm presses into (the target
// included: the fingers may touch it, not push it); from the grasp on, only what the arm's
// links press into. The rehearsal carries the lifted object rigidly from where it rests, not as
// the fingers will hold it, so its brushes as it lifts are no evidence; a wrist swung into a
// neighbour as the hand settles onto its grasp is a side pick learned with that place free.
std::optional<RehearsalStrike> SchemaPlayer::strikeOnTheStoredWay(World& world, Robot& robot, const schema::Schema& schema,
                                                                  const schema::GraspCorrection& way) const {
  const std::string& target = schema.root.object;
  // a motion onto a table part (a place) is not checked
  if (config_.decline_struck_clearance <= 0.0 || !scene_->spec().find_object(target)) return std::nullopt;
  RehearsalScene check = emptyHandedScene(world, target, config_.decline_struck_clearance);
  check.carried_strikes = false;
  return rehearseInScene(world, robot, schema, way, check, std::numeric_limits<double>::infinity()).strike;
}

namespace {

// One leaf of a stored schema played on the robot: its trajectory followed from the hand with
// the target's frame now, then the hand brought to where the leaf ends (at rest where the
// gripper acts, near enough where the hand passed through a boundary), and the gripper command.
class LeafReplay {
 public:
  // `frame_now` is the target's frame now (robot base), read each step when the path follows it
  LeafReplay(World& world, Robot& robot, const PlayerConfig& config, const Pose& base, const Pose& grasp,
             const std::function<schema::ExecutionStatus()>& tick, const std::function<const char*()>& cause,
             const std::function<Pose()>& frame_now)
      : world_(world), robot_(robot), config_(config), base_(base), grasp_(grasp), tick_(tick), cause_(cause),
        frame_now_(frame_now) {}

  // Plays `trajectory` (schema frame, hand as the schema sees it) ending in `command`; the
  // failure, "" when the leaf went through. `frame` is the target's frame `trajectory` was
  // generated in; `follow`: the path is carried along as that frame moves.
  std::string play(const motion::Trajectory& trajectory, const Pose& frame, bool follow, const std::string& label,
                   motion::GripperCommand command, const std::function<Pose()>& schema_hand) {
    generated_in_ = frame;
    follow_ = follow;
    end_ = base_ * trajectory.back().pose * grasp_;
    letting_go_ = command == motion::GripperCommand::Open && config_.let_go_on_contact && robot_.gripper().graspedBody(world_) >= 0;
    if (std::string failure = followPath(trajectory, label, schema_hand); !failure.empty()) return failure;
    if (letting_go_ && !set_down_early_) lowerTheRest();
    std::string failure;
    if (set_down_early_) {
      // the object stands; the fingers open below
    } else if (command != motion::GripperCommand::None) {
      failure = comeToRest(label, command);
    } else {
      failure = passThrough(label);
    }
    if (!failure.empty()) return failure;
    if (command == motion::GripperCommand::Close) (void)robot_.grasp(world_);
    if (command == motion::GripperCommand::Open) robot_.release(world_);
    return "";
  }

 private:
  // Over the last centimetres of a set-down the hand goes slowly enough to feel the support.
  void slowDown() {
    if (!careful_ && config_.set_down_speed > 0.0)
      careful_.emplace(robot_.arm(), config_.set_down_speed, robot_.arm().config().max_angular_speed);
  }
  void slowNearEnd() {
    if (!careful_ && (robot_.arm().tcpPose(world_).position - end_.position).norm() < config_.set_down_distance) slowDown();
  }
  // Felt set down: the hand stays where it is and opens.
  bool setDownHere() {
    if (!feltSetDown(robot_, world_, end_.position, config_.set_down_distance)) return false;
    robot_.arm().setTarget(robot_.arm().tcpPose(world_));
    return set_down_early_ = true;
  }

  // The path's clock in samples runs one sample per control step, unless the hand lags (phase
  // stopping: the lag in units of its thresholds; beyond 1 the clock runs at 1 / lag).
  double clockRate(const Pose& hand, const Pose& on_path) const {
    double lag = 0.0;
    if (config_.lag_distance > 0.0) lag = (hand.position - on_path.position).norm() / config_.lag_distance;
    if (config_.lag_angle > 0.0) lag = std::max(lag, hand.orientation.angularDistance(on_path.orientation) / config_.lag_angle);
    return lag <= 1.0 ? 1.0 : 1.0 / lag;
  }

  std::string followPath(const motion::Trajectory& trajectory, const std::string& label, const std::function<Pose()>& schema_hand) {
    const bool phase_stopping = config_.lag_distance > 0.0 || config_.lag_angle > 0.0;
    const double start = world_.time();
    const double last = static_cast<double>(trajectory.size() - 1);
    for (double at = 0.0;;) {
      Pose point = poseAt(trajectory, at);
      if (follow_) {
        const Pose frame = frame_now_();
        point = carriedAlong(point, frame, last > 0.0 ? at / last : 1.0);
        end_ = base_ * carriedAlong(trajectory.back().pose, frame, 1.0) * grasp_;
      }
      robot_.arm().setTarget(base_ * point * grasp_);
      robot_.step(world_);
      const MotionStatus s = robot_.arm().status();
      if (s == MotionStatus::Blocked || s == MotionStatus::NotReachable)
        return "segment " + label + ": the arm is " + explainStatus(robot_.arm(), s);
      if (letting_go_) {
        slowNearEnd();
        if (setDownHere()) return "";
      }
      if (tick_() == schema::ExecutionStatus::Preempted) return std::string("schema preempted during ") + label + ": " + cause_();
      if (world_.time() - start > config_.leaf_timeout) return "segment " + label + ": timed out";
      if (at >= last) return "";
      at = std::min(last, at + (phase_stopping ? clockRate(schema_hand(), point) : 1.0));
    }
  }

  // `point` (robot base) carried along by the share `weight` of the target's motion since the
  // path was generated, that motion taken in the target's own axes so a turn pivots about it
  Pose carriedAlong(const Pose& point, const Pose& frame_now, double weight) const {
    const Pose local = generated_in_.inverse() * frame_now;
    Pose share;
    share.position = weight * local.position;
    share.orientation = Eigen::Quaterniond::Identity().slerp(weight, local.orientation);
    return generated_in_ * share * generated_in_.inverse() * point;
  }

  // The path's clock ran out with the hand still on its way down (it lags the path): the rest
  // of the way is as careful, and stops as soon, as on the path.
  void lowerTheRest() {
    slowDown();
    robot_.arm().setTarget(end_);
    for (const double since = world_.time(); world_.time() - since < config_.settle_timeout;) {
      robot_.step(world_);
      if (setDownHere() || robot_.arm().status() != MotionStatus::Moving) break;
    }
  }

  // The fingers open or close here: the hand must be at rest where the teacher's was. A
  // set-down held back a few millimetres short because the object already stands on its
  // support is done (the stored end is the demonstrating hand's, 2 mm over contact): the hand
  // lets go there, as the teacher's would; whether it stands where the plan wants is for the
  // predicates.
  std::string comeToRest(const std::string& label, motion::GripperCommand command) {
    const MotionResult settled = robot_.moveTo(world_, end_, config_.settle_timeout);
    const bool set_down = command == motion::GripperCommand::Open && settled.status == MotionStatus::Blocked &&
                          feltSetDown(robot_, world_, end_.position, config_.set_down_distance);
    if (settled.status == MotionStatus::Reached || set_down) return "";
    return "segment " + label + ": end pose " +
           (settled.status == MotionStatus::Moving ? std::string("not reached in time") : explainStatus(robot_.arm(), settled.status));
  }

  // A boundary the hand crosses without stopping (entering or leaving the surveillance sphere):
  // the next segment takes over once the hand is near it, as the teacher's did.
  std::string passThrough(const std::string& label) {
    robot_.arm().setTarget(end_);
    const double since = world_.time();
    while (true) {
      const Pose now = robot_.arm().tcpPose(world_);
      if ((now.position - end_.position).norm() < config_.pass_distance &&
          now.orientation.angularDistance(end_.orientation) < config_.pass_angle)
        return "";
      const MotionStatus s = robot_.arm().status();
      if (s == MotionStatus::Blocked || s == MotionStatus::NotReachable || world_.time() - since > config_.settle_timeout)
        return "segment " + label + ": end pose " +
               (s == MotionStatus::Moving || s == MotionStatus::Reached ? std::string("not reached in time") : explainStatus(robot_.arm(), s));
      robot_.step(world_);
    }
  }

  World& world_;
  Robot& robot_;
  const PlayerConfig& config_;
  const Pose& base_;
  const Pose& grasp_;
  const std::function<schema::ExecutionStatus()>& tick_;
  const std::function<const char*()>& cause_;
  const std::function<Pose()>& frame_now_;
  Pose generated_in_;
  bool follow_ = false;
  Pose end_;
  bool letting_go_ = false;
  bool set_down_early_ = false;
  std::optional<ScopedSpeedLimits> careful_;
};

}  // namespace

PlayOutcome SchemaPlayer::play(World& world, Robot& robot, const schema::Schema& schema, bool decline_struck) const {
  PlayOutcome out;
  schema::SchemaExecution run(schema);
  const double dt = world.model().timestep();
  // the schemata octamp learns have one target object (the abstract schema's), so that is the
  // one object the emphasis and the preemption check need to see each tick
  std::array<schema::ObjectObservation, 1> seen{};
  const std::string target = schema.root.object;
  // the base is a fixed body: its frame is read once, not every control step
  const Pose base = robotBase(world);
  const Pose base_inv = base.inverse();
  // set before the way is chosen: the rehearsal predicts the controller as it will run
  const ControllerConfig& arm = robot.arm().config();
  const ScopedSpeedLimits limits(robot.arm(), arm.max_linear_speed * config_.speed_headroom,
                                 arm.max_angular_speed * config_.speed_headroom);
  const auto t_choice = Clock::now();
  std::optional<profiling::Scope> choice_scope(std::in_place, "choose way");
  const ReplayWay way = chooseWay(world, robot, schema);
  const std::optional<RehearsalStrike> strike =
      decline_struck && way.empty_handed ? strikeOnTheStoredWay(world, robot, schema, way.correction) : std::nullopt;
  choice_scope.reset();
  out.timings.trajectory_ms += msSince(t_choice);
  if (strike) {
    out.declined = true;
    out.failure = "declined: the stored motion's rehearsal presses " + world.model().bodyName(strike->by) + " into " +
                  world.model().bodyName(strike->body);
    return out;
  }
  const schema::GraspCorrection& correction = way.correction;
  out.other_way_round = way.other_way_round;
  out.fingers_rolled = way.fingers_rolled;
  out.frame_turn = schema.held ? 0.0 : 2.0 * std::atan2(correction.turn.orientation.z(), correction.turn.orientation.w());
  // A schema learned with an object in the hand moves that object: its stored TCP path is
  // mapped through the grasp the hand has now (trajectory * D), so the object retraces the
  // demonstrated object path whichever side or height it is held by. The schema itself (its
  // releasers, its segments' starts) sees the hand as the demonstration's would be, hand * D^-1.
  const Pose& d = correction.grasp;
  const Pose d_inv = d.inverse();
  // the target's frame as the motion is replayed in it (turned with the side approach); the yaw
  // it is taken near is the demonstration's, fixed over the play
  const std::optional<double> reference = frameReference(world, schema);
  const auto frameNow = [&]() { return base_inv * targetFrame(*scene_, world, target, reference) * correction.turn; };
  const std::function<Pose()> schemaHand = [&]() { return base_inv * robot.arm().tcpPose(world) * d_inv; };
  const std::function<schema::ExecutionStatus()> tick = [&]() {
    const auto t0 = Clock::now();
    seen[0] = {target, frameNow()};
    const auto status = run.tick(schemaHand(), seen);
    out.timings.traversal_ms += msSince(t0);
    return status;
  };
  const std::function<const char*()> cause = [&]() { return schema::to_string(run.cause()); };
  const std::function<Pose()> frameNowFn = frameNow;
  const Pose frame_at_start = frameNow();
  const int target_body = scene_->spec().find_object(target) ? scene_->objectBody(target) : -1;

  while (true) {
    const auto status = tick();
    if (status == schema::ExecutionStatus::Succeeded) break;
    if (status == schema::ExecutionStatus::Preempted) {
      out.failure = std::string("schema preempted: ") + schema::to_string(run.cause()) + " (" + target + ")";
      return out;
    }
    if (status == schema::ExecutionStatus::Blocked) {
      out.failure = "schema blocked: no released segment and the post-condition does not hold";
      return out;
    }
    const schema::Behaviour* leaf = run.active_leaf();
    if (!leaf->primitive) {
      out.failure = "segment " + leaf->label + " has no motion primitive (abstract schema)";
      return out;
    }
    const std::string leaf_label = leaf->label;
    const motion::GripperCommand command = leaf->gripper_at_end;
    // the segment starts from the target's pose now (or as the schema started): a pushed object
    // is followed (Fig. 9)
    const auto t0 = Clock::now();
    const Pose frame = config_.follow_target == TargetFollowing::SchemaStart ? frame_at_start : frameNow();
    motion::Trajectory trajectory = leaf->primitive->generate_in_world(schemaHand(), frame, dt);
    if (way.other_way_round) trajectory = motion::roll_the_other_way(trajectory, kHalfTurnRoll);
    out.timings.trajectory_ms += msSince(t0);
    // a target in the hand moves with the path: following it would chase the hand
    const bool follow = config_.follow_target == TargetFollowing::Continuous &&
                        !(target_body >= 0 && robot.gripper().graspedBody(world) == target_body);
    out.failure = LeafReplay(world, robot, config_, base, d, tick, cause, frameNowFn)
                      .play(trajectory, frame, follow, leaf_label, command, schemaHand);
    if (!out.failure.empty()) return out;
    if (tick() != schema::ExecutionStatus::Running) continue;  // the loop's tick reports it
    run.complete_active_leaf();
  }
  out.completed = true;
  return out;
}

}  // namespace octamp::sim
