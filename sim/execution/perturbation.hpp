#pragma once
// Scenario events that disturb an object with a physical force (MuJoCo's applied body force
// for a short time, never a teleport): a push of a given force, or a displacement along the
// table that the force tracks, at a simulated time, when the hand comes near the object or
// when an action of the plan starts.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/world/world.hpp"

namespace octamp::sim {

/// An object slid along the table, as a hand slides it: its origin is led by (dx, dy) m and
/// turned by `yaw` rad about the vertical over the perturbation's duration (minimum-jerk), by a
/// force that tracks that path low on the object, so friction does not tip it.
struct Displacement {
  Eigen::Vector2d shift = Eigen::Vector2d::Zero();  ///< m, world frame
  double yaw = 0.0;                                 ///< rad
};

/// One disturbance. Text form (for --perturb):
///   OBJECT:FX,FY,FZ[:DURATION]@TRIGGER        a push, newtons, world frame (0.1 s by default)
///   OBJECT:move=DX,DY[,DYAW][:DURATION]@TRIGGER  a displacement, m and degrees (0.5 s)
///   OBJECT:knock=DX,DY[:DURATION]@TRIGGER    the object's top led by (dx, dy) m (0.3 s) and let
///                                            go, as a finger knocks a cup's rim: whether it
///                                            tips over or rocks back is the physics'
/// with TRIGGER "t=S" (S s of simulated time after execution starts), "near=D" (the hand's TCP
/// within D m of the object) or "action=N" (when the N-th action executed starts, from 1),
/// optionally after "replay," (the trigger counts only while a stored motion plays, not while
/// the teacher demonstrates), e.g. "whiteb:0,6,0:0.1@near=0.12", "redc:move=0.05,0@replay,near=0.2".
struct Perturbation {
  std::string object;                       ///< scenario object name
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  std::optional<Displacement> move;         ///< set: a displacement, `force` unused
  bool at_the_top = false;                  ///< a knock: `move` leads a point 1 cm below the object's top
  double duration = 0.1;                    ///< s the force acts
  std::optional<double> at_time;            ///< trigger: simulated time from the start
  std::optional<double> near;               ///< trigger: hand distance, m
  std::optional<int> at_action;             ///< trigger: the N-th action executed starts
  bool during_replay_only = false;          ///< the trigger counts only while a stored motion plays
  /// the text form it was parsed from, as a batch records it (one built or changed in code
  /// sets it itself)
  std::string text;
};

/// Parses the text form. @throws std::invalid_argument naming what is wrong.
[[nodiscard]] Perturbation parse_perturbation(const std::string& text);

/// Applies a list of pushes as the simulation runs; each fires once.
class PerturbationSchedule {
 public:
  PerturbationSchedule() = default;
  /// @param bodies the body id of each perturbation's object, in order.
  /// @param table_top world height of the table's top: a slide or a knock waits until its
  ///        object stands on the table (a box on a tower, a cup over the bottle or in the hand
  ///        is not slid along the table); none: wherever it is.
  PerturbationSchedule(std::vector<Perturbation> pushes, std::vector<int> bodies, double start_time,
                       std::optional<double> table_top = std::nullopt);

  /// Call after every step with the TCP position, whether a stored motion is playing and what
  /// tells the body the hand holds (-1: none; asked only when a trigger comes): starts,
  /// continues or ends pushes.
  void update(World& world, const Eigen::Vector3d& tcp, bool replaying, const std::function<int()>& held_body);
  /// Call as each action of a plan starts: "action=N" triggers count these.
  void actionStarted() noexcept { ++actions_started_; }
  /// Simulated seconds from `now` until every disturbance that fired has its displacement
  /// measured (0 when none is pending).
  [[nodiscard]] double secondsToMeasure(double now) const noexcept;
  /// Human-readable log of the pushes that fired ("t=3.215 s: pushed whiteb by (0, 6, 0) N ...")
  /// and how far each moved its object: a push half a second after its force ended, a
  /// displacement as its hold at the end ended.
  [[nodiscard]] const std::vector<std::string>& fired() const noexcept { return fired_; }
  /// Horizontal displacement of each disturbance's object from its start to its measurement
  /// (negative while unknown), metres: for a displacement, what the physics made of it.
  [[nodiscard]] const std::vector<double>& displacements() const noexcept { return moved_; }
  /// Whether each disturbance fired.
  [[nodiscard]] bool hasFired(std::size_t i) const noexcept { return started_[i] >= 0.0; }

 private:
  void knock(World& world, std::size_t i, double elapsed);

  std::vector<Perturbation> pushes_;
  std::vector<int> bodies_;
  std::vector<double> started_;  // sim time a push started, or -1
  std::vector<bool> done_;
  std::vector<Eigen::Vector3d> start_position_;
  std::vector<double> start_yaw_;
  std::vector<double> push_height_;  // world z at which a displacement's force acts
  std::vector<Eigen::Vector3d> knocked_point_;  // a knock's point, in the object's frame
  std::vector<double> moved_;
  int actions_started_ = 0;
  double start_time_ = 0.0;
  std::optional<double> table_top_;
  std::vector<std::string> fired_;
};

}  // namespace octamp::sim
