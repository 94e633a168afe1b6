#pragma once
// Point-to-point motion as a first-order linear dynamical system ẋ = −k (x − g) in position and
// the matching geodesic decay in orientation. Globally stable: from any start the error
// shrinks monotonically to zero, also when speeds are capped.

#include <limits>
#include <span>

#include "core/geometry/pose.hpp"
#include "core/motion/trajectory.hpp"

namespace octamp::motion {

/// Parameters of an Lds. Units: metres, radians, seconds.
struct LdsParameters {
  Pose goal;                        ///< attractor, in the primitive's working frame
  double gain = 2.0;                ///< 1/s, position error decay rate
  double angular_gain = 2.0;        ///< 1/s, orientation error decay rate
  double max_speed = std::numeric_limits<double>::infinity();          ///< m/s
  double max_angular_speed = std::numeric_limits<double>::infinity();  ///< rad/s
  double duration = 2.0;            ///< s, nominal duration (the demonstrated one)
};

/// How fit() turns a demonstration into parameters.
struct LdsFitOptions {
  double residual_at_duration = 0.01;  ///< error fraction left at the demonstrated duration
  double speed_margin = 1.25;          ///< cap = margin · peak demonstrated speed
  double min_speed = 0.05;             ///< m/s floor for the cap, for near-still demonstrations
  double min_angular_speed = 0.2;      ///< rad/s floor for the angular cap
};

/// A stable point-to-point attractor. Immutable after construction; step() is allocation-free.
class Lds {
 public:
  /// @throws std::invalid_argument on non-positive gains, speeds or duration.
  explicit Lds(LdsParameters parameters);

  /// Goal = last demonstrated pose; gains so that the demonstrated duration leaves
  /// `residual_at_duration` of the error; speed caps from the demonstrated peak speeds.
  /// @throws std::invalid_argument with fewer than two samples or non-increasing times.
  [[nodiscard]] static Lds fit(std::span<const double> times, std::span<const Pose> poses,
                               const LdsFitOptions& options = {});

  /// One exact-discretisation step of length `dt` from `current`.
  [[nodiscard]] Pose step(const Pose& current, double dt) const;
  /// Samples t = 0, dt, …, duration (the last sample lands on `duration`).
  [[nodiscard]] Trajectory rollout(const Pose& start, double dt, double duration) const;
  /// Rollout over the nominal duration.
  [[nodiscard]] Trajectory rollout(const Pose& start, double dt) const {
    return rollout(start, dt, parameters_.duration);
  }

  [[nodiscard]] const LdsParameters& parameters() const { return parameters_; }

 private:
  LdsParameters parameters_;
};

/// Number of samples a rollout of `duration` at `dt` produces; shared by all primitives.
/// @throws std::invalid_argument when dt <= 0 or duration < 0.
[[nodiscard]] std::size_t sample_count(double dt, double duration);

}  // namespace octamp::motion
