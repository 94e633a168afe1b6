#pragma once
// Scenario events that push an object with a physical force (MuJoCo's applied body force for
// a short time, never a teleport), at a simulated time or when the hand comes near the object.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/world/world.hpp"

namespace octamp::sim {

/// One push. Text form (for --perturb): OBJECT:FX,FY,FZ[:DURATION]@TRIGGER with TRIGGER
/// "t=S" (S s of simulated time after execution starts) or "near=D" (the hand's TCP within
/// D m of the object), e.g. "whiteb:0,6,0:0.1@near=0.12". Forces in newtons, world frame.
struct Perturbation {
  std::string object;                       ///< scenario object name
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  double duration = 0.1;                    ///< s the force acts
  std::optional<double> at_time;            ///< trigger: simulated time from the start
  std::optional<double> near;               ///< trigger: hand distance, m
};

/// Parses the text form. @throws std::invalid_argument naming what is wrong.
[[nodiscard]] Perturbation parse_perturbation(const std::string& text);

/// Applies a list of pushes as the simulation runs; each fires once.
class PerturbationSchedule {
 public:
  PerturbationSchedule() = default;
  /// @param bodies the body id of each perturbation's object, in order.
  PerturbationSchedule(std::vector<Perturbation> pushes, std::vector<int> bodies, double start_time);

  /// Call after every step with the TCP position: starts, continues or ends pushes.
  void update(World& world, const Eigen::Vector3d& tcp);
  /// Human-readable log of the pushes that fired ("t=3.215 s: pushed whiteb by (0, 6, 0) N ...")
  /// and, half a second after each push ended, how far it moved the object.
  [[nodiscard]] const std::vector<std::string>& fired() const noexcept { return fired_; }
  /// Horizontal displacement of each push's object, start to half a second after the push
  /// (negative while unknown), metres.
  [[nodiscard]] const std::vector<double>& displacements() const noexcept { return moved_; }

 private:
  std::vector<Perturbation> pushes_;
  std::vector<int> bodies_;
  std::vector<double> started_;  // sim time a push started, or -1
  std::vector<bool> done_;
  std::vector<Eigen::Vector3d> start_position_;
  std::vector<double> moved_;
  double start_time_ = 0.0;
  std::vector<std::string> fired_;
};

}  // namespace octamp::sim
