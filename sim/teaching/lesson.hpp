#pragma once
// One demonstration in progress: the teacher's hands on this robot in this world. What every
// skill is made of — guided motions (go, rise, close, carry, lower), what a person sees of the
// scene (where objects stand, which corridors are free, how high to carry) — and the one
// rehearsal mechanism all skills share: trying a way on a copy of the scene before going it.

#include <functional>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "sim/control/robot.hpp"
#include "sim/scenario/task_scene.hpp"
#include "sim/teaching/teaching_oracle.hpp"

namespace octamp::sim {

inline constexpr double kPi = std::numbers::pi;

// lowest the pads of a level hand may come to a surface: the wrist sphere (radius 0.055 m, on
// the tool axis 0.178 m behind the pads) would touch it below this
inline constexpr double kMinPadHeight = 0.06;
// m the carried object's lowest point keeps above everything it is carried across, and the
// least it keeps where the arm cannot reach higher (Lesson::carryTo)
inline constexpr double kCarryClearance = 0.08;
inline constexpr double kMinCarryClearance = 0.03;

/// The pinch direction of a top-down tool, as an angle about the vertical.
[[nodiscard]] double toolYaw(const Pose& tcp);

class Lesson;
/// A way of going on that the teacher tries in rehearsal (the rest of a skill, or what follows it).
using FollowUp = std::function<std::optional<std::string>(Lesson&)>;

/// The teacher's hands in one demonstration (or in a rehearsal of one, on a copy of the scene).
/// Failures are named "phase: what stopped it".
class Lesson {
 public:
  Lesson(const TaskScene& scene, World& world, Robot& robot, const OracleConfig& config, std::mt19937_64& rng)
      : scene_(scene), world_(world), robot_(robot), config_(config), rng_(rng) {}

  /// Uniform in [-a, a]: the small variation by which no two demonstrations are alike.
  double jitter(double a) { return a * std::uniform_real_distribution<double>(-1.0, 1.0)(rng_); }

  Eigen::Vector3d jitterXY(double a) { return {jitter(a), jitter(a), 0.0}; }

  /// The body of a scenario object or a table part, by its PDDL name.
  int body(const std::string& name) const;

  bool isPart(const std::string& name) const;

  Pose tcp() const { return robot_.arm().tcpPose(world_); }

  /// The tool yaw of the arm's present configuration with the last wrist joint (A7) centred:
  /// the faces nearest it leave A7 the most travel either way. (Over the table's outer parts
  /// the elbow twists A1, A3 and A5 by a radian each, so a fixed yaw would put A7 at its limit.)
  double centredWristYaw();

  /// The lowest hand height at which the held object passes over everything standing on the
  /// table with `clearance` to spare, given how far the hand is above the held object's lowest point.
  double safeHeight(int held, double hand_above_bottom, double clearance) const;

  /// Whether an object other than `held` stands where the held object, its lowest point at
  /// `bottom_z`, would meet it on the straight horizontal way from `from` to `to` (the held
  /// object's axis; only x and y are read): within both radii and 2 cm of that line, its top
  /// above the held object's lowest point.
  /// The highest top of the other objects beneath `held`'s top within both their radii of its
  /// axis (what a cup lifted off the bottle or another cup was over); the table when none.
  double topBeneath(int held) const;
  bool standsInTheWay(int held, const Eigen::Vector3d& from, const Eigen::Vector3d& to, double bottom_z) const;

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
                                     const Pose& lower);

  /// carryTo at a given `clearance`: up to the safe height where the hand is below it, across
  /// at that height, then to `above`.
  std::optional<std::string> carryWith(int held, const Eigen::Vector3d& hand_from_bottom, const Pose& above,
                                       double clearance);

  /// Lowers the held object to `goal`. A person lowering an object stops when they feel it
  /// set down: held back near the goal with the object resting on what is below, the hand is
  /// there. The goal is 2 mm over contact as the grasp was when the carry began, and a bottle
  /// held by its conical neck creeps down in the fingers over a carry (3.5 mm over 5 s, the pads
  /// closing after it), so it may stand on the support a few millimetres before the hand
  /// reaches its goal: the arm held back there is not blocked, the object is down.
  std::optional<std::string> lower(const Pose& goal);

  double approachAbove() { return config_.approach_height + jitter(config_.height_noise); }

  /// The free top surface a held object is set down on: a part's centre, or the top of an
  /// object at its axis.
  Eigen::Vector3d supportTop(const std::string& name) const;

  /// One guided motion of the hand to `target`; a failure is named "phase: what stopped it".
  std::optional<std::string> go(const Pose& target, const std::string& phase, double timeout_factor = 1.0);

  /// A person lifts the hand clear of everything before crossing the table.
  std::optional<std::string> rise(double height, const std::string& phase);

  /// Closes the hand; a failure when the fingers do not end up holding `object`.
  std::optional<std::string> closeOn(const std::string& object);

  /// A failure of `phase` when `object` is no longer in the hand.
  std::optional<std::string> checkHeld(const std::string& object, const std::string& phase);

  // ---- side grasps (vessels) ----
  /// The side approach whose corridor is free: the hand comes in along `yaw` with the open
  /// fingers 11 cm wide, so an object standing within that corridor on the near side would be
  /// struck. Among free corridors the preferred direction comes first.
  std::optional<double> freeApproach(const std::string& object, const std::vector<double>& preferred) const;

  /// Whether nothing but `own` (and what the hand holds) stands within 30 cm behind `p` along
  /// the approach `yaw`, in the width of the hand and wrist: where the fingers come in from, or
  /// where the wrist sits when the hand is at `p`.
  bool corridorFree(const Eigen::Vector3d& p, double yaw, int own) const;

  /// Tries `act` on a copy of the scene — nothing recorded, the same hand-shake — and says
  /// whether it got through: a person feels whether the wrist will go a way before going it.
  /// Inside a rehearsal nothing is rehearsed again: the imagined follow-up of a pick goes its
  /// usual (first) way: nesting would multiply the cost of a pick by the follow-up's
  /// alternatives (up to 10 picks x 5 placements) for the rare pick that only a second-choice
  /// turn would save.
  /// Getting through is also leaving everything else where it stood: a way off a cup just set
  /// down whose wrist sweeps the bottle off its part beside it gets through as far as the hand
  /// is concerned, and is no way a person who watched it would take.
  bool rehearse(const FollowUp& act);

  [[nodiscard]] const TaskScene& scene() const { return scene_; }
  [[nodiscard]] World& world() { return world_; }
  [[nodiscard]] const World& world() const { return world_; }
  [[nodiscard]] Robot& robot() { return robot_; }
  [[nodiscard]] const OracleConfig& config() const { return config_; }
  /// This lesson is a rehearsal on a copy of the scene: nothing in it is rehearsed again.
  [[nodiscard]] bool imagining() const { return imagining_; }

 private:
  const TaskScene& scene_;
  World& world_;
  Robot& robot_;
  const OracleConfig& config_;
  std::mt19937_64& rng_;
  bool imagining_ = false;
};

}  // namespace octamp::sim
