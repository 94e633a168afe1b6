#include "sim/teaching/teaching_oracle.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "core/profiling/time_ledger.hpp"
#include "core/statespace/seed_mixing.hpp"
#include "sim/control/scripted.hpp"
#include "sim/grasp/held_object.hpp"

namespace octamp::sim {

namespace {

constexpr double kPi = std::numbers::pi;
// lowest the pads of a level hand may come to a surface: the wrist sphere (radius 0.055 m, on
// the tool axis 0.178 m behind the pads) would touch it below this
constexpr double kMinPadHeight = 0.06;
// half the height of a finger pad: a top grasp reaches this far below the tool centre point
constexpr double kPadHalfHeight = 0.0225;
// a covering cup's floor plate (6 mm) rests on the bottle's mouth and its wall reaches down over
// the neck, which widens from 0.025 m at the mouth to the bottle's 0.040 m 5 cm lower: the cup's
// wall (0.037 m) is the outermost thing for the top 3.5 cm of the neck. Fingers closing on the
// cup lower down would stop on the bottle, so a covering cup is held with the pads' lower edges
// at most this far below its top. Not the whole 3.5 cm: the neck's twelve plates reach
// 0.0252 + 0.3 d m out at d below the mouth, 3.5 % more at their corners, and a cup lands up
// to 3 mm off the bottle's axis. 1.9 cm below the mouth leaves the pads 5 mm outside the
// neck's corners there and 2.2 cm of wall between them; lower, the neck presses a pad through
// the cup's wall as the cup lands, and opening the hand drags the cup off the mouth
constexpr double kCoverBand = 0.006 + 0.019;
// m the carried object's lowest point keeps above everything it is carried across, and the
// least it keeps where the arm cannot reach higher (carryTo)
constexpr double kCarryClearance = 0.08;
constexpr double kMinCarryClearance = 0.03;
// how far (m) and how much (rad) an object the hand neither held nor took may have moved when a
// rehearsed way counts as having left it alone: a brush that shifts a cup a few millimetres
// leaves it standing, one that moves it a centimetre has pushed it
constexpr double kDisturbedDistance = 0.01;
constexpr double kDisturbedAngle = 0.2;
// m from its goal within which a lowering held back with the object resting on something has set
// it down (the stored replay's PlayerConfig::set_down_distance)
constexpr double kSetDownDistance = 0.02;

double toolYaw(const Pose& tcp) {
  // the pinch direction of a top-down tool, as an angle about the vertical
  const Eigen::Vector3d y = tcp.orientation * Eigen::Vector3d::UnitY();
  // topDownOrientation(yaw) turns the tool's y axis to the angle yaw - pi/2
  return std::atan2(y.y(), y.x()) + kPi / 2.0;
}

/// One demonstration in progress: the teacher's hands on this robot in this world.
class Lesson {
 public:
  Lesson(const TaskScene& scene, World& world, Robot& robot, const OracleConfig& config, std::mt19937_64& rng)
      : scene_(scene), world_(world), robot_(robot), config_(config), rng_(rng) {}

  /// Uniform in [-a, a]: the small variation by which no two demonstrations are alike.
  double jitter(double a) { return a * std::uniform_real_distribution<double>(-1.0, 1.0)(rng_); }
  Eigen::Vector3d jitterXY(double a) { return {jitter(a), jitter(a), 0.0}; }

  /// The body of a scenario object or a table part, by its PDDL name.
  int body(const std::string& name) const {
    for (const auto& p : scene_.spec().table_parts)
      if (p == name) return scene_.partBody(p);
    return scene_.objectBody(name);
  }
  bool isPart(const std::string& name) const {
    const auto& parts = scene_.spec().table_parts;
    return std::find(parts.begin(), parts.end(), name) != parts.end();
  }
  Pose tcp() const { return robot_.arm().tcpPose(world_); }
  /// The tool yaw of the arm's present configuration with the last wrist joint (A7) centred:
  /// the faces nearest it leave A7 the most travel either way. (Over the table's outer parts
  /// the elbow twists A1, A3 and A5 by a radian each, so a fixed yaw would put A7 at its limit.)
  double centredWristYaw() {
    JointVector q = robot_.arm().referenceJoints();
    q[6] = 0.0;
    return toolYaw(robot_.arm().forwardKinematics(q));
  }
  /// The lowest hand height at which the held object passes over everything standing on the
  /// table with `clearance` to spare, given how far the hand is above the held object's lowest point.
  double safeHeight(int held, double hand_above_bottom, double clearance) const {
    double top = 0.0;
    for (const auto& o : scene_.spec().objects) {
      const int ob = scene_.objectBody(o.name);
      if (ob != held) top = std::max(top, world_.worldBoundingBox(ob).max().z());
    }
    for (const auto& p : scene_.spec().table_parts) top = std::max(top, scene_.partTop(p));
    return top + clearance + hand_above_bottom;
  }

  /// Whether an object other than `held` stands where the held object, its lowest point at
  /// `bottom_z`, would meet it on the straight horizontal way from `from` to `to` (the held
  /// object's axis; only x and y are read): within both radii and 2 cm of that line, its top
  /// above the held object's lowest point.
  bool standsInTheWay(int held, const Eigen::Vector3d& from, const Eigen::Vector3d& to, double bottom_z) const {
    const AlignedBox held_box = world_.localBoundingBox(held);
    const double held_radius = 0.5 * std::max(held_box.sizes().x(), held_box.sizes().y());
    const Eigen::Vector2d a = from.head<2>(), ab = to.head<2>() - a;
    for (const auto& o : scene_.spec().objects) {
      const int ob = scene_.objectBody(o.name);
      if (ob == held) continue;
      const AlignedBox box = world_.worldBoundingBox(ob);
      if (box.max().z() <= bottom_z) continue;
      const Eigen::Vector2d p = world_.bodyPose(ob).position.head<2>();
      const double t = ab.squaredNorm() > 1e-12 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
      const AlignedBox local = world_.localBoundingBox(ob);
      const double radius = 0.5 * std::max(local.sizes().x(), local.sizes().y());
      if ((a + t * ab - p).norm() < radius + held_radius + 0.02) return true;
    }
    return false;
  }

  /// Carries the held object to `above` (then the caller lowers it): straight when that line
  /// passes over everything, else up to the safe height first and across at it. A person lifts
  /// a bottle over a stack of cups rather than through it, with a hand's width to spare
  /// (kCarryClearance: the learned replay of the up-over-down carry rounds its corners, a fitted
  /// DMP does, and the stack it meets later stands a few millimetres differently). Where that
  /// does not go through, felt in rehearsal together with `lower`, the set-down that follows,
  /// it carries with the least clearance (kMinCarryClearance): out of reach (a bottle over a
  /// two-cup stack puts the hand at 1.14 m, the wrist at its limit), or a set-down that the
  /// higher carry leaves blocked and the lower one does not.
  std::optional<std::string> carryTo(int held, const Eigen::Vector3d& hand_from_bottom, const Pose& above,
                                     const Pose& lower) {
    if (tcp().position.z() < safeHeight(held, hand_from_bottom.z(), kCarryClearance) &&
        !rehearse([&](Lesson& l) -> std::optional<std::string> {
          if (auto e = l.carryWith(held, hand_from_bottom, above, kCarryClearance)) return e;
          return l.lower(lower);
        }))
      return carryWith(held, hand_from_bottom, above, kMinCarryClearance);
    return carryWith(held, hand_from_bottom, above, kCarryClearance);
  }

  /// carryTo at a given `clearance`: up to the safe height where the hand is below it, across
  /// at that height, then to `above`.
  std::optional<std::string> carryWith(int held, const Eigen::Vector3d& hand_from_bottom, const Pose& above,
                                       double clearance) {
    const Pose now = tcp();
    const double safe = safeHeight(held, hand_from_bottom.z(), clearance);
    if (std::min(now.position.z(), above.position.z()) >= safe) return go(above, "transfer");
    const double z = std::max({safe, now.position.z(), above.position.z()});
    if (now.position.z() < z - 0.005)
      if (auto e = go({Eigen::Vector3d(now.position.x(), now.position.y(), z), now.orientation}, "lift over")) return e;
    if (auto e = go({Eigen::Vector3d(above.position.x(), above.position.y(), z), above.orientation}, "carry over")) return e;
    return go(above, "transfer");
  }

  /// Lowers the held object to `goal`. A person lowering an object stops when they feel it
  /// set down: held back near the goal with the object resting on what is below, the hand is
  /// there. The goal is 2 mm over contact as the grasp was when the carry began, and a bottle
  /// held by its conical neck creeps down in the fingers over a carry (3.5 mm over 5 s, the pads
  /// closing after it), so it may stand on the support a few millimetres before the hand
  /// reaches its goal: the arm held back there is not blocked, the object is down.
  std::optional<std::string> lower(const Pose& goal) {
    auto e = go(goal, "lower");
    if (e && feltSetDown(robot_, world_, goal.position, kSetDownDistance))
      return std::nullopt;
    return e;
  }
  double approachAbove() { return config_.approach_height + jitter(config_.height_noise); }

  /// The free top surface a held object is set down on: a part's centre, or the top of an
  /// object at its axis.
  Eigen::Vector3d supportTop(const std::string& name) const {
    if (isPart(name)) {
      const Eigen::Vector2d c = scene_.partRegion(name).region.center();
      return {c.x(), c.y(), scene_.partTop(name)};
    }
    const int b = body(name);
    const AlignedBox box = world_.worldBoundingBox(b);
    const Eigen::Vector3d p = world_.bodyPose(b).position;
    return {p.x(), p.y(), box.max().z()};
  }

  /// One guided motion of the hand to `target`; a failure is named "phase: what stopped it".
  std::optional<std::string> go(const Pose& target, const std::string& phase, double timeout_factor = 1.0) {
    const MotionResult r = robot_.moveTo(world_, target, timeout_factor * config_.timeout);
    if (r.status == MotionStatus::Reached) return std::nullopt;
    return phase + ": " + (r.status == MotionStatus::Moving ? std::string("timed out") : explainStatus(robot_.arm(), r.status));
  }

  /// A person lifts the hand clear of everything before crossing the table.
  std::optional<std::string> rise(double height, const std::string& phase) {
    const Pose now = tcp();
    if (now.position.z() >= height - 0.01) return std::nullopt;
    return go({Eigen::Vector3d(now.position.x(), now.position.y(), height), now.orientation}, phase);
  }

  /// Closes the hand; a failure when the fingers do not end up holding `object`.
  std::optional<std::string> closeOn(const std::string& object) {
    const int b = body(object);
    if (robot_.grasp(world_) != b) {
      char gap[32];
      std::snprintf(gap, sizeof gap, "%.1f mm", robot_.gripper().width(world_) * 1000.0);
      return "grasp: the fingers closed to " + std::string(gap) + " without holding " + object;
    }
    return std::nullopt;
  }

  /// A failure of `phase` when `object` is no longer in the hand.
  std::optional<std::string> checkHeld(const std::string& object, const std::string& phase) {
    if (robot_.gripper().graspedBody(world_) != body(object)) return phase + ": " + object + " slipped out of the grasp";
    return std::nullopt;
  }

  // ---- grasps from above (boxes; vessels by the rim; upside-down cups by their bottom) ----
  /// Top pick: over the object, straight down, close, lift to carry height. A vessel is taken
  /// `grasp_below_top` under its top; `lift_speed` > 0 lifts it clear of its support slowly first.
  std::optional<std::string> pickFromAbove(const std::string& object, double grasp_below_top, double lift_speed) {
    const int b = body(object);
    const Pose pose = world_.bodyPose(b);
    const std::string& type = scene_.spec().object(object).type;
    // a box or a 12-sided vessel looks the same every symmetric turn: take the pair of faces
    // nearest the yaw the wrist has with A7 centred. Nearest the present tool yaw would let the
    // wrist wind up over a plan, a quarter turn at a time, into its joint limit
    const double yaw = nearestSymmetricYaw(pose, centredWristYaw(), type == "box" ? kPi / 2.0 : kPi / 6.0);
    const Eigen::Quaterniond down = topDownOrientation(yaw);
    robot_.release(world_);
    if (auto e = rise(config_.free_height + jitter(config_.height_noise), "rise")) return e;
    const AlignedBox box = world_.worldBoundingBox(b);
    // boxes are pinched at their centre; vessels a little under their top, where the walls are
    const double z = type == "box" ? pose.position.z() : box.max().z() - grasp_below_top;
    const Eigen::Vector3d grasp = Eigen::Vector3d(pose.position.x(), pose.position.y(), z) + jitterXY(0.002);
    // straight over to a point just inside the 0.2 m surveillance sphere above the object, then
    // straight down: the fingers come from above, where neighbouring stacks cannot be
    const Eigen::Vector3d above = grasp + Eigen::Vector3d(0, 0, approachAbove()) + jitterXY(config_.position_noise);
    // A hand left facing sideways by a side placement is first turned to face down where it
    // is, up in the free space, and given the time that takes: from such a posture (A2 at its
    // limit, the wrist straight, as place-side-inverted leaves it) the turn stalls and the
    // controller's joint-space detour swings the base joint half a turn at half speed, about
    // 6 s before the hand can turn, more than the usual 8 s for the whole approach leaves.
    if (const Pose hand = tcp(); hand.orientation.angularDistance(down) > kPi / 4.0)
      if (auto e = go({hand.position, down}, "turn down", 2.5)) return e;
    if (auto e = go({above, down}, "approach")) return e;
    if (auto e = go({grasp, down}, "descend")) return e;
    if (auto e = closeOn(object)) return e;
    // lifting a cup off what it sits on: straight up, slowly, until its rim is clear, so friction
    // at the rim does not drag or tip what is underneath
    if (lift_speed > 0.0) {
      const ScopedSpeedLimits slow(robot_.arm(), lift_speed, robot_.arm().config().max_angular_speed);
      if (auto e = go({grasp + Eigen::Vector3d(0, 0, 0.06), down}, "lift clear")) return e;
    }
    const Eigen::Vector3d lifted(grasp.x(), grasp.y(), config_.carry_height + jitter(config_.height_noise));
    if (auto e = go({lifted, down}, "lift")) return e;
    return checkHeld(object, "lift");
  }

  /// Sets the held object's lowest point down on `support`'s top, centred on it, from above.
  /// `origin_above_top`, when given, is where the held object's origin comes to rest above the
  /// support's top instead of its lowest point touching it (a cup covering the bottle).
  std::optional<std::string> placeOnto(const std::string& object, const std::string& support,
                                       std::optional<double> origin_above_top = std::nullopt) {
    if (auto e = checkHeld(object, "carry")) return e;
    const int b = body(object);
    const Pose hand = tcp();
    const AlignedBox box = world_.worldBoundingBox(b);
    const Eigen::Vector3d origin = world_.bodyPose(b).position;
    const double rest = origin_above_top ? origin.z() - *origin_above_top : box.min().z();
    const Eigen::Vector3d hand_from_bottom = hand.position - Eigen::Vector3d(origin.x(), origin.y(), rest);
    // the object lands where the support's top is; a hair above it so the hand never presses
    // the object into the support
    const Eigen::Vector3d bottom = supportTop(support) + jitterXY(0.002) + Eigen::Vector3d(0, 0, 0.002);
    const Eigen::Vector3d goal = bottom + hand_from_bottom;
    // the same straight-over-then-down as a pick, above the support's own origin (its centre, or
    // a part's top) so the descent starts inside the support's surveillance sphere; never less
    // than 8 cm above the place pose, so the held object comes down onto it, not sideways
    const double frame_z = isPart(support) ? supportTop(support).z() : world_.bodyPose(body(support)).position.z();
    const Eigen::Vector3d above(goal.x(), goal.y(), std::max(frame_z + approachAbove(), goal.z() + 0.08));
    // a held box may be set down turned by any quarter turn (it looks the same), so the wrist
    // takes the quarter turn that brings A7 nearest its centre, never winding up towards a limit
    Eigen::Quaterniond orientation = hand.orientation;
    if (scene_.spec().object(object).type == "box") {
      const double now_yaw = toolYaw(hand);
      const double want = centredWristYaw();
      const double turn = (kPi / 2.0) * std::round(std::remainder(want - now_yaw, 2.0 * kPi) / (kPi / 2.0));
      orientation = Eigen::Quaterniond(Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ())) * hand.orientation;
    }
    // the held object hangs below the hand: turning the hand about the vertical through the hand
    // keeps it over the same place
    if (auto e = carryTo(b, hand_from_bottom, {above + jitterXY(config_.position_noise), orientation}, {goal, orientation}))
      return e;
    if (auto e = lower({goal, orientation})) return e;
    robot_.release(world_);
    const Pose now = tcp();
    return go({Eigen::Vector3d(now.position.x(), now.position.y(),
                               std::max(now.position.z() + 0.08, config_.free_height + jitter(config_.height_noise))),
               now.orientation},
              "retreat");
  }

  // ---- side grasps (vessels) ----
  /// The side approach whose corridor is free: the hand comes in along `yaw` with the open
  /// fingers 11 cm wide, so an object standing within that corridor on the near side would be
  /// struck. Among free corridors the preferred direction comes first.
  std::optional<double> freeApproach(const std::string& object, const std::vector<double>& preferred) const {
    const int b = body(object);
    const Eigen::Vector3d p = world_.bodyPose(b).position;
    for (const double yaw : preferred)
      if (corridorFree(p, yaw, b)) return yaw;
    return std::nullopt;
  }

  /// Whether nothing but `own` (and what the hand holds) stands within 30 cm behind `p` along
  /// the approach `yaw`, in the width of the hand and wrist: where the fingers come in from, or
  /// where the wrist sits when the hand is at `p`.
  bool corridorFree(const Eigen::Vector3d& p, double yaw, int own) const {
    const Eigen::Vector2d dir(std::cos(yaw), std::sin(yaw));
    for (const auto& o : scene_.spec().objects) {
      const int ob = scene_.objectBody(o.name);
      if (ob == own || robot_.gripper().graspedBody(world_) == ob) continue;
      const Eigen::Vector2d q = world_.bodyPose(ob).position.head<2>() - p.head<2>();
      const double along = -q.dot(dir);             // how far back along the approach it stands
      const double across = std::abs(q.x() * dir.y() - q.y() * dir.x());
      const AlignedBox b = world_.localBoundingBox(ob);
      const double radius = 0.5 * std::max(b.sizes().x(), b.sizes().y());
      if (along > 0.0 && along < 0.30 && across < radius + 0.075) return false;
    }
    return true;
  }

  /// What the teacher will do next with what it picks (pick2place, pick2pour), rehearsed with
  /// the pick so that the grasp suits it.
  using FollowUp = std::function<std::optional<std::string>(Lesson&)>;

  /// Tries `act` on a copy of the scene — nothing recorded, the same hand-shake — and says
  /// whether it got through: a person feels whether the wrist will go a way before going it.
  /// Inside a rehearsal nothing is rehearsed again: the imagined follow-up of a pick goes its
  /// usual (first) way: nesting would multiply the cost of a pick by the follow-up's
  /// alternatives (up to 10 picks x 5 placements) for the rare pick that only a second-choice
  /// turn would save.
  /// Getting through is also leaving everything else where it stood: a way off a cup just set
  /// down whose wrist sweeps the bottle off its part beside it gets through as far as the hand
  /// is concerned, and is no way a person who watched it would take.
  template <typename Act>
  bool rehearse(Act&& act) {
    if (imagining_) return true;
    const profiling::Scope scope("rehearsal");
    World imagined = world_.clone();
    Robot hand = robot_;
    hand.setObserver({});
    std::mt19937_64 same_rng = rng_;
    Lesson rehearsal(scene_, imagined, hand, config_, same_rng);
    rehearsal.imagining_ = true;
    const int held_before = hand.gripper().graspedBody(imagined);
    std::vector<std::pair<int, Pose>> standing;
    for (const auto& o : scene_.spec().objects)
      if (const int b = scene_.objectBody(o.name); b != held_before) standing.emplace_back(b, imagined.bodyPose(b));
    if (act(rehearsal).has_value()) return false;
    const int held_after = hand.gripper().graspedBody(imagined);
    for (const auto& [b, was] : standing) {
      if (b == held_after) continue;
      const Pose now = imagined.bodyPose(b);
      if ((now.position - was.position).norm() > kDisturbedDistance ||
          now.orientation.angularDistance(was.orientation) > kDisturbedAngle)
        return false;
    }
    return true;
  }

  /// Side pick: the first free corridor (in the order of `preferred`) and wrist roll (the
  /// fingers either way up: the gripper is symmetric, but A7 is not, and a vessel that is to be
  /// turned next needs half a turn of travel left) with which the pick — and what follows it,
  /// when the teacher knows — goes through in rehearsal; the first free one otherwise.
  std::optional<std::string> pickBySide(const std::string& object, const std::vector<double>& preferred,
                                        double height_above_table, const FollowUp& then = {}) {
    std::vector<std::pair<double, double>> ways;  // (corridor yaw, wrist roll)
    for (const double yaw : preferred)
      if (freeApproach(object, {yaw}))
        for (const double roll : {0.0, kPi}) ways.emplace_back(yaw, roll);
    if (ways.empty()) return "approach: every side corridor to " + object + " is blocked by a neighbour";
    std::optional<std::pair<double, double>> pick_alone;  // the first way whose pick goes through
    for (const auto& candidate : ways) {
      // named copies, not structured bindings: clang 14 (the sanitizer build) cannot capture those
      const double yaw = candidate.first, roll = candidate.second;
      bool picked = false;
      const bool through = rehearse([&](Lesson& l) {
        auto e = l.pickBySideWith(object, yaw, roll, height_above_table);
        picked = !e;
        if (!e && then) e = then(l);
        return e;
      });
      if (through) return pickBySideWith(object, yaw, roll, height_above_table);
      if (picked && !pick_alone) pick_alone = std::make_pair(yaw, roll);
    }
    const auto way = pick_alone.value_or(ways.front());
    return pickBySideWith(object, way.first, way.second, height_above_table);
  }

  /// Side pick along corridor `yaw` with wrist roll `roll`, the pads `height_above_table` over
  /// the object's bottom: in level beside it, close, lift.
  std::optional<std::string> pickBySideWith(const std::string& object, double yaw, double roll, double height_above_table) {
    const int b = body(object);
    const Pose pose = world_.bodyPose(b);
    const double face = nearestSymmetricYaw(pose, yaw, kPi / 6.0);
    const Eigen::Quaterniond side = sideOrientation(face) * Eigen::Quaterniond(Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()));
    const Eigen::Vector3d dir(std::cos(face), std::sin(face), 0.0);
    const AlignedBox box = world_.worldBoundingBox(b);
    const Eigen::Vector3d grasp = Eigen::Vector3d(pose.position.x(), pose.position.y(), box.min().z() + height_above_table) +
                                  Eigen::Vector3d(0, 0, jitter(0.002));
    robot_.release(world_);
    if (std::abs(std::remainder(face, 2.0 * kPi)) < kPi / 4.0) {
      // the corridor from the robot's own side (both neighbouring parts occupied): a level hand
      // there brings the wrist towards the shoulder, and 10 cm short of an object on the middle
      // part no height above the table leaves the elbow (A4, 2.06 rad) enough reach. So the hand
      // comes down over the object's own part, turning level on the way, to 6 cm short of it and
      // 2 cm above the grasp, and goes in from there
      // Over the object the hand first turns about the vertical to the one facing from which
      // turning level is a pitch about the horizontal axis across the approach: the wrist then
      // swings back along the corridor found free. Turned level by the shortest turn from the
      // facing it came with, the tool axis would sweep sideways on the way down and the wrist
      // (18 cm behind the pads) pass a few centimetres over the neighbour's top, where a replay
      // a little lower strikes it
      const Pose now = tcp();
      const Eigen::Vector3d over(pose.position.x(), pose.position.y(), std::max(now.position.z(), config_.free_height));
      const Eigen::Vector3d across(dir.y(), -dir.x(), 0.0);
      const Eigen::Quaterniond facing = Eigen::Quaterniond(Eigen::AngleAxisd(-kPi / 2.0, across)) * side;
      if (auto e = go({over, facing}, "over")) return e;
      const Eigen::Vector3d near = grasp - (0.06 + jitter(0.003)) * dir + Eigen::Vector3d(0, 0, 0.02);
      if (auto e = go({near, side}, "approach")) return e;
    } else {
      // in beside the object, fingers level and 8 cm short of it, a little above its top (inside
      // its surveillance sphere, so the transit there is one straight segment); then down beside
      // it and straight in, so the open fingers never sweep across its top
      const Eigen::Vector3d pre = grasp - (0.08 + jitter(0.003)) * dir;
      const Eigen::Vector3d pre_high(pre.x(), pre.y(), std::max(box.max().z() + 0.06, grasp.z() + 0.03));
      if (auto e = go({pre_high + jitterXY(config_.position_noise), side}, "approach")) return e;
      if (auto e = go({pre, side}, "align")) return e;
    }
    if (auto e = go({grasp, side}, "enter")) return e;
    if (auto e = closeOn(object)) return e;
    // from the robot's side the lift also leans away from the robot, keeping the wrist off the
    // shoulder; 10 cm up is enough for a cup to be turned over in the hand without touching
    const bool robot_side = std::abs(std::remainder(face, 2.0 * kPi)) < kPi / 4.0;
    const Eigen::Vector3d lifted =
        robot_side ? Eigen::Vector3d(grasp + Eigen::Vector3d(0, 0, 0.10 + jitter(config_.height_noise)) + 0.04 * dir)
                   : Eigen::Vector3d(grasp + Eigen::Vector3d(0, 0, 0.15 + jitter(config_.height_noise)));
    if (auto e = go({lifted, side}, "lift")) return e;
    return checkHeld(object, "lift");
  }

  /// How a vessel is turned in the hand before it is set down.
  struct Turn {
    double angle = 0.0;  ///< roll about the approach axis, rad (0: no turn)
    double lift = 0.12;  ///< pad height over the part while turning, m
    double yaw = 0.0;    ///< turn of the hand about the vertical on the way to the part, rad
  };

  /// Sets a side-held vessel down on the part, upright or upside down, then backs off along
  /// the approach and rises. A vessel held the other way up (or left on its side) is first
  /// turned about the (horizontal) approach. The hand goes no lower than kMinPadHeight above
  /// the part: below it the wrist meets the table, so a vessel held higher on its wall than
  /// that is let go just above the part and drops the rest of the way onto its rim or bottom.

  std::optional<std::string> placeBySide(const std::string& object, const std::string& part, bool want_upright) {
    if (auto e = checkHeld(object, "carry")) return e;
    // the roll about the approach axis (horizontal in a side grasp) that brings the vessel's
    // axis up (or down): a half turn when it is held the other way up, less when a motion that
    // went wrong left it on its side — a person finishes the turn before setting it down
    const Pose held_hand = tcp();
    const Eigen::Vector3d a = held_hand.orientation * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d v = world_.bodyPose(body(object)).orientation * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d w(0.0, 0.0, want_upright ? 1.0 : -1.0);
    const Eigen::Vector3d vp = v - v.dot(a) * a, wp = w - w.dot(a) * a;
    const double roll = std::atan2(a.dot(vp.cross(wp)), vp.dot(wp));
    // the wrist sits 18 cm behind the pads along the approach, at the pads' height: set down
    // with the hand facing the part from a neighbour, it comes down onto what stands there.
    // So the hand turns about the vertical on the way, as little as frees the part behind the
    // wrist; it keeps its heading when that is free, or when no turn frees it. Kept, the
    // heading may not go at all: a bottle that poured across the middle part, the hand turned
    // 30 degrees towards the cup on the way (pour), brought back to the right part pointing
    // along the table runs A6 into its limit on the transfer; then the turns that keep the
    // part behind the wrist free are tried after it
    const Eigen::Vector3d dest = supportTop(part);
    const double heading = std::atan2(a.y(), a.x());
    std::vector<double> yaws;
    const bool kept_free = corridorFree(dest, heading, body(object));
    if (kept_free) yaws.push_back(0.0);
    for (const double t : {kPi / 6.0, -kPi / 6.0, kPi / 3.0, -kPi / 3.0})
      if (corridorFree(dest, heading + t, body(object))) yaws.push_back(t);
    if (!kept_free) yaws.push_back(0.0);
    std::vector<Turn> ways;
    if (std::abs(roll) <= 0.35) {
      ways.push_back(Turn{});
    } else if (std::abs(roll) > 2.6) {
      // a half turn has no shortest way round: first the way that brings A7 back towards its
      // centre (it has too little travel left for the other), then the other; the vessel turns
      // about the pads, its far end at most 6 cm from them, so 12 cm of pad height over the part
      // clears the table, more clears what stands on the neighbouring parts
      const double centring = robot_.arm().referenceJoints()[6] > 0.0 ? -kPi : kPi;
      for (const double lift : {0.12, 0.20}) {
        ways.push_back({centring, lift});
        ways.push_back({-centring, lift});
      }
    } else {
      // the rest of a turn a stored motion began and left unfinished: the short way first,
      // then the long way round, back through where the vessel started: a wrist that stopped
      // the turn at A7's limit cannot go on the short way
      ways = {{roll, 0.12}, {roll, 0.20}, {roll - std::copysign(2.0 * kPi, roll), 0.12},
              {roll - std::copysign(2.0 * kPi, roll), 0.20}};
    }
    std::vector<Turn> tried;
    for (const double y : yaws)
      for (Turn way : ways) {
        way.yaw = y;
        tried.push_back(way);
      }
    if (tried.size() == 1) return placeBySideWith(object, part, tried.front());
    // a person feels whether the wrist will go round before going: each way is tried on a copy
    // of the scene (nothing recorded, the same hand-shake), the first that sets the vessel down
    // is performed; when none does, the first is, and fails where the physics says
    for (const Turn& way : tried)
      if (rehearse([&](Lesson& l) { return l.placeBySideWith(object, part, way); })) return placeBySideWith(object, part, way);
    return placeBySideWith(object, part, tried.front());
  }

  /// placeBySide in one way `turn`: turn the vessel in the hand, carry it over the part, lower
  /// it, let go and leave it by the first way off that leaves the scene standing.
  std::optional<std::string> placeBySideWith(const std::string& object, const std::string& part, const Turn& turn) {
    if (turn.angle != 0.0) {
      const Pose hand = tcp();
      const Eigen::Vector3d up(hand.position.x(), hand.position.y(),
                               std::max(hand.position.z(), supportTop(part).z() + turn.lift));
      if (auto e = go({up, hand.orientation}, "lift to turn")) return e;
      // at most a quarter turn per motion, so the controller turns the way it is told
      const int steps = static_cast<int>(std::ceil(std::abs(turn.angle) / (kPi / 2.0 + 0.05)));
      for (int k = 1; k <= steps; ++k) {
        const Eigen::Quaterniond rolled =
            hand.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(turn.angle * k / steps, Eigen::Vector3d::UnitZ()));
        if (auto e = go({up, rolled}, "turn over")) return e;
      }
      if (auto e = checkHeld(object, "turn over")) return e;
    }
    const int b = body(object);
    const Pose held = tcp();
    // the vessel turns with the hand about the pads
    const Eigen::Quaterniond heading(Eigen::AngleAxisd(turn.yaw, Eigen::Vector3d::UnitZ()));
    const Pose hand{held.position, heading * held.orientation};
    const AlignedBox box = world_.worldBoundingBox(b);
    const Eigen::Vector3d origin = world_.bodyPose(b).position;
    const Eigen::Vector3d hand_from_bottom = heading * (held.position - Eigen::Vector3d(origin.x(), origin.y(), box.min().z()));
    const Eigen::Vector3d top = supportTop(part) + jitterXY(0.002);
    Eigen::Vector3d goal = top + Eigen::Vector3d(0, 0, 0.002) + hand_from_bottom;
    goal.z() = std::max(goal.z(), top.z() + kMinPadHeight);
    const Eigen::Vector3d above = goal + Eigen::Vector3d(0, 0, 0.12 + jitter(config_.height_noise));
    // over what stands in the way, as any carry: a bottle that has just poured stands beside
    // the cup it poured into, its bottom below the neighbouring cups' rims, and taken straight
    // back to its part it sweeps a cup off the middle part. Only then: lifting over everything
    // on the table whenever anything there is taller takes the hand half a metre up for a cup
    // set down where it was turned, and leaves the arm in a posture that blocks the next pour
    const Pose transfer{Eigen::Vector3d(above.x(), above.y(), std::max(above.z(), hand.position.z())), hand.orientation};
    if (standsInTheWay(b, origin, transfer.position - hand_from_bottom, box.min().z())) {
      if (auto e = carryTo(b, hand_from_bottom, transfer, {goal, hand.orientation})) return e;
    } else if (auto e = go(transfer, "transfer")) {
      return e;
    }
    if (auto e = go({above, hand.orientation}, "approach")) return e;
    if (auto e = lower({goal, hand.orientation})) return e;
    // imagined, a placing ends with the vessel set down in the hand: the ways being weighed
    // differ in the turn and the lowering, and letting go and backing off are what they are
    if (imagining_) return std::nullopt;
    robot_.release(world_);
    const Eigen::Vector3d dir = hand.orientation * Eigen::Vector3d::UnitZ();
    // placed from the robot's side: backing off towards the robot folds the elbow past its
    // limit, so the open fingers rise straight off the vessel first. From elsewhere the hand
    // backs off along its approach, unless the wrist cannot: a half turn can leave A7 so near
    // its limit that a few centimetres back run it in, and a person whose hand will not go
    // back that way lifts it off. And the other way round: a hand rising off a cup set down
    // beside the covered bottle that touches it backs off instead. Felt in rehearsal, as any
    // way a person is unsure of
    const bool robot_side = std::abs(std::atan2(dir.y(), dir.x())) < kPi / 4.0;
    const FollowUp rise = [&](Lesson& l) { return l.riseOff(dir); };
    const FollowUp back = [&](Lesson& l) { return l.backOff(dir, hand.orientation); };
    const FollowUp& usual = robot_side ? rise : back;
    const FollowUp& other = robot_side ? back : rise;
    // When neither leaves the scene standing -- a cup set down upright on the middle part with
    // the bottle on the right one: rising off it turns the hand down with the wrist through
    // the bottle, backing off brings the forearm onto it -- the hand rises level until the
    // wrist is over everything and turns down only there
    const FollowUp high = [&](Lesson& l) { return l.riseHigh(); };
    // the usual way when it goes, else the other, else straight up; the usual one when none does
    const FollowUp& way_off = rehearse(usual) ? usual : rehearse(other) ? other : rehearse(high) ? high : usual;
    return way_off(*this);
  }

  /// Leaves a vessel just let go of: the open fingers (11 cm apart round a 7.4 cm cup) rise
  /// straight off it, and the hand turns down again over the part.
  std::optional<std::string> riseOff(const Eigen::Vector3d& dir) {
    const Pose now = tcp();
    if (auto e = go({now.position + Eigen::Vector3d(0, 0, 0.06), now.orientation}, "retreat")) return e;
    const Eigen::Vector3d over(now.position.x() + 0.06 * dir.x(), now.position.y() + 0.06 * dir.y(), config_.free_height);
    // the wrist a half turn in the hand has wound up (A3 and A5 near their limits) turns down
    // only by the controller's joint-space detour, a swing of the open hand high over the
    // robot that takes longer than the usual 8 s; it is given the player's 20 s
    return go({over, topDownOrientation(centredWristYaw())}, "clear", 2.5);
  }

  /// Leaves a vessel just let go of: the open fingers rise straight off it and on up, the hand
  /// still level, until the wrist is over everything on the table, and only there turn down.
  std::optional<std::string> riseHigh() {
    const Pose now = tcp();
    if (auto e = go({now.position + Eigen::Vector3d(0, 0, 0.06), now.orientation}, "retreat")) return e;
    // nothing held: 12 cm over the tallest thing on the table
    const Eigen::Vector3d high(now.position.x(), now.position.y(), std::max(config_.free_height, safeHeight(-1, 0.0, 0.12)));
    if (auto e = go({high, now.orientation}, "rise")) return e;
    return go({high, topDownOrientation(centredWristYaw())}, "clear", 2.5);
  }

  /// Leaves a vessel just let go of by backing the hand, held at `orientation`, off along its
  /// approach `dir`, then up.
  std::optional<std::string> backOff(const Eigen::Vector3d& dir, const Eigen::Quaterniond& orientation) {
    const Eigen::Vector3d back = tcp().position - (0.10 + jitter(0.01)) * dir;
    if (auto e = go({back, orientation}, "retreat")) return e;
    return go({Eigen::Vector3d(back.x(), back.y(), std::max(back.z() + 0.08, config_.free_height)), orientation},
              "clear");
  }

  /// Where the bottle is brought beside the cup and how high its mouth ends over the rim.
  struct PourWay {
    double beside = 0.13;     ///< m from the cup's axis to the hand, back along the approach
    double clearance = 0.03;  ///< m from the rim up to the mouth at full tilt
    double lead = 0.04;       ///< m the mouth stays short of the cup's axis (the stream carries on)
    /// rad the hand turns about the vertical on the carry, towards the line from the bottle to
    /// the cup (at most the angle to it): the upright bottle turns about its own axis
    double turn = 0.0;
  };

  /// Pours the held bottle into the cup: the first way that, in rehearsal, gets the water into
  /// the cup (a person sees where the stream goes and corrects the next try), the usual one
  /// when none does.
  std::optional<std::string> pour(const std::string& cup, const std::string& bottle) {
    // The last three turn the hand on the way. A bottle taken from the right part for a cup on
    // the left one is held with the hand pointing 60 degrees to the left (the corridor over the
    // middle part is where a third vessel stands); carried over as taken, the hand comes to the
    // cup pointing outwards with the wrist so near the shoulder that the elbow runs out (A4 at
    // its limit) in all five ways above. Turned 30 degrees towards the cup, the wrist (18 cm
    // behind the pads) comes from 0.40 m to 0.57 m from the robot's axis for a cup at the
    // part's centre, and the forearm, which then lies over the middle part, passes over the
    // vessel there only with the mouth 7 cm over the rim; from that height the stream carries
    // on further, so the mouth stays 6 cm short of the cup's axis instead of the usual 4 cm
    const std::vector<PourWay> ways{{0.13, 0.03},
                                    {0.16, 0.03},
                                    {0.13, 0.05},
                                    {0.10, 0.03},
                                    {0.16, 0.05},
                                    {0.13, 0.07, 0.06, kPi / 6.0},
                                    {0.13, 0.08, 0.06, kPi / 6.0},
                                    {0.13, 0.07, 0.06, kPi / 4.0}};
    for (const PourWay& way : ways)
      if (rehearse([&](Lesson& l) { return l.pourAndSee(cup, bottle, way); })) return pourWith(cup, bottle, way);
    return pourWith(cup, bottle, ways.front());
  }

  /// Pours and looks where the water went: into the cup, as the task says it must.
  std::optional<std::string> pourAndSee(const std::string& cup, const std::string& bottle, const PourWay& way) {
    if (auto e = pourWith(cup, bottle, way)) return e;
    robot_.wait(world_, 0.4);
    try {
      const auto facts = scene_.readFacts(world_);
      if (std::find(facts.begin(), facts.end(), "(in " + cup + " water)") == facts.end()) return "the water missed";
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::nullopt;
  }

  /// Pours in one way `way`: carries the bottle beside the cup, then tilts it (pourInto).
  std::optional<std::string> pourWith(const std::string& cup, const std::string& bottle_name, const PourWay& way) {
    // carry the bottle high over whatever stands between (the pour's own transfer is a straight
    // line at pouring height, which from the far part sweeps the bottle through the middle one)
    // to beside the cup, on the side the hand faces it from, then pour
    const Pose hand = tcp();
    const int bottle = body(bottle_name);
    const Eigen::Vector3d c = world_.bodyPose(body(cup)).position;
    const Eigen::Vector3d b = world_.bodyPose(bottle).position;
    const Eigen::Vector3d taken = hand.orientation * Eigen::Vector3d::UnitZ();
    const double off = std::remainder(std::atan2(c.y() - b.y(), c.x() - b.x()) - std::atan2(taken.y(), taken.x()), 2.0 * kPi);
    const double heading = std::copysign(std::min(way.turn, std::abs(off)), off);
    // turned about the vertical through the pads, the upright bottle turns about its own axis
    const Eigen::Quaterniond over = Eigen::Quaterniond(Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ())) * hand.orientation;
    Eigen::Vector3d ahead = over * Eigen::Vector3d::UnitZ();
    ahead.z() = 0.0;
    ahead.normalize();
    const double towards = ahead.dot(c - b) >= 0.0 ? 1.0 : -1.0;
    const Eigen::Vector3d beside = c - towards * way.beside * ahead;
    // as carryTo: a hand's width over everything, or (felt in rehearsal) the least clearance
    const double hand_above_bottom = hand.position.z() - world_.worldBoundingBox(bottle).min().z();
    const auto carry = [&](Lesson& l, double clearance) -> std::optional<std::string> {
      const double high = std::max(hand.position.z(), l.safeHeight(bottle, hand_above_bottom, clearance));
      if (auto e = l.go({Eigen::Vector3d(hand.position.x(), hand.position.y(), high), hand.orientation}, "carry up")) return e;
      return l.go({Eigen::Vector3d(beside.x(), beside.y(), high), over}, "carry over");
    };
    const double clearance =
        rehearse([&](Lesson& l) { return carry(l, kCarryClearance); }) ? kCarryClearance : kMinCarryClearance;
    if (auto e = carry(*this, clearance)) return e;
    PourConfig config;
    config.mouth_clearance = way.clearance;
    config.lead = way.lead;
    const ScriptResult r = pourInto(world_, robot_, scene_.spec().object(cup).body, config);
    if (!r.ok) return r.failure;
    return std::nullopt;
  }

  const TaskScene& scene_;
  World& world_;
  Robot& robot_;
  const OracleConfig& config_;
  std::mt19937_64& rng_;
  bool imagining_ = false;  ///< this lesson is a rehearsal on a copy of the scene
};

// the request's text hashed from the teacher's seed: a demonstration's variation depends on
// them alone, on every platform
std::uint64_t requestSeed(std::uint64_t seed, const TeachingRequest& request) {
  std::uint64_t h = statespace::kFnvOffsetBasis ^ seed;
  for (const auto* a : {&request.previous, &request.now, &request.next}) h = statespace::fnv1a(a->str() + "|", h);
  return statespace::splitmix64(h);
}

const std::string& arg(const schema::SymbolicAction& a, std::size_t i) {
  if (i >= a.args.size()) throw std::invalid_argument("teacher: '" + a.str() + "' lacks argument " + std::to_string(i + 1));
  return a.args[i];
}

}  // namespace

TeachingOracle::TeachingOracle(const TaskScene& scene, std::uint64_t seed, OracleConfig config)
    : scene_(&scene), config_(config), seed_(seed) {}

TeacherOutcome TeachingOracle::demonstrate(World& world, Robot& robot, const TeachingRequest& request) {
  std::mt19937_64 rng(requestSeed(seed_, request));
  Lesson lesson(*scene_, world, robot, config_, rng);
  const ControllerConfig normal = robot.arm().config();
  // a person's pace varies from one demonstration to the next
  const double pace = 1.0 + lesson.jitter(config_.speed_noise);
  const ScopedSpeedLimits paced(robot.arm(), normal.max_linear_speed * pace, normal.max_angular_speed * pace);
  const std::string& op = request.now.name;
  const std::string& next = request.next.name;
  std::optional<std::string> failure;
  if (op == "pick-top") {
    failure = lesson.pickFromAbove(arg(request.now, 0), 0.02, 0.0);
  } else if (op == "place-top") {
    failure = lesson.placeOnto(arg(request.now, 0), arg(request.now, 1));
  } else if (op == "pick-bottom" || op == "unstack-cup" || op == "uncover") {
    // an upside-down cup is taken by its bottom, which faces up; off another cup or the
    // bottle it is first lifted straight up and slowly (the rim rests on what is below)
    const bool off_something = op != "pick-bottom";
    // a cup over the bottle shows only its floor above the bottle's mouth (the bottle's neck
    // fills the rest of it), and a cup that is to cover the bottle next must go down over the
    // neck: both are held by that top band alone, the pads' lower edges clear of the mouth
    double below_top = 0.025;
    if (op == "uncover" || next == "cover") below_top = -(kPadHalfHeight - kCoverBand);
    failure = lesson.pickFromAbove(arg(request.now, 0), below_top, off_something ? 0.05 : 0.0);
  } else if (op == "place-bottom" || op == "stack-cup" || op == "cover") {
    // the cup's opening faces down: it lands on its rim, over the part, the cup or the bottle
    const std::string& support = arg(request.now, 1);
    // covering: the cup goes down over the neck until its floor rests on the mouth, so its
    // origin (the outside of its floor) ends a floor's thickness above the mouth
    failure = lesson.placeOnto(arg(request.now, 0), support, op == "cover" ? std::optional<double>(0.006) : std::nullopt);
  } else if (op == "pick-side" || op == "pick-side-inverted") {
    const std::string& object = arg(request.now, 0);
    const std::string& type = scene_->spec().object(object).type;
    // the wrist (a 5.5 cm sphere 18 cm behind the pads) must clear the table, so a cup is
    // held high on its wall, the bottle at its middle (least torque, the water sloshes least)
    double height = type == "cup" ? 0.068 : 0.10;
    // pick2turn: a cup about to be turned over is held as low as the wrist allows, so that
    // after the half turn the pads sit as high above its rim as possible and it drops the least
    // (a cup is 9 cm tall: held at h it ends 9 - h above what was its bottom)
    const bool turn_next = (op == "pick-side" && next == "place-side-inverted") ||
                           (op == "pick-side-inverted" && next == "place-side");
    if (type == "cup" && turn_next) height = kMinPadHeight;
    std::vector<double> preferred{kPi / 3.0, -kPi / 3.0, kPi / 6.0, -kPi / 6.0, 0.0};
    if (next == "pour" && request.next.args.size() >= 3) {
      // pick2pour: come in so the hand faces along the line to the cup; the tilt about the
      // pinch axis then swings the mouth towards the cup, not back over the bottle's own part
      const Eigen::Vector3d b = world.bodyPose(scene_->objectBody(object)).position;
      const Eigen::Vector3d c = world.bodyPose(scene_->objectBody(request.next.args[0])).position;
      if (c.y() > b.y()) std::swap(preferred[0], preferred[1]);
    } else if (!next.empty() && request.next.args.size() >= 2 && next.rfind("place", 0) == 0) {
      // pick2place: come in from the side away from the destination, so carrying it there is a
      // forward motion of the arm and the fingers never sweep over the destination part
      const Eigen::Vector3d b = world.bodyPose(scene_->objectBody(object)).position;
      const std::string& to = request.next.args[1];
      if (lesson.isPart(to) && lesson.supportTop(to).y() > b.y()) std::swap(preferred[0], preferred[1]);
    }
    Lesson::FollowUp then;
    if ((next == "place-side" || next == "place-side-inverted") && request.next.args.size() >= 2) {
      const std::string part = request.next.args[1];
      const bool upright = next == "place-side";
      then = [object, part, upright](Lesson& l) { return l.placeBySide(object, part, upright); };
    } else if (next == "pour" && request.next.args.size() >= 2) {
      const std::string cup = request.next.args[0];
      // the usual pour only: the pour's own alternatives are the pour's to choose, later
      then = [cup, object](Lesson& l) { return l.pourWith(cup, object, Lesson::PourWay{}); };
    }
    failure = lesson.pickBySide(object, preferred, height, then);
  } else if (op == "place-side" || op == "place-side-inverted") {
    // place-side sets a vessel down upright, place-side-inverted upside down: the teacher turns
    // it over in the hand when it is held the other way up
    failure = lesson.placeBySide(arg(request.now, 0), arg(request.now, 1), op == "place-side");
  } else if (op == "pour") {
    failure = lesson.pour(arg(request.now, 0), arg(request.now, 1));
  } else {
    throw std::invalid_argument("teacher: no demonstration known for operator '" + op + "'");
  }
  return {!failure.has_value(), failure.value_or("")};
}

}  // namespace octamp::sim
