#pragma once
// A segment's motion primitive, chosen from what the demonstration looks like: a straight,
// monotone point-to-point motion becomes an Lds; anything shaped (curved path, back-and-forth,
// a rotation that leaves the geodesic such as a pour) becomes a position + quaternion DMP that
// is run after a linear reach to its demonstrated start (the anti-overshoot strategy).
// Primitives live in the target object's frame; generate_in_world() maps them with the object's
// current pose.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "core/geometry/pose.hpp"
#include "core/motion/dmp.hpp"
#include "core/motion/lds.hpp"
#include "core/motion/quaternion_dmp.hpp"
#include "core/motion/trajectory.hpp"

namespace octamp::motion {

/// Which family a primitive belongs to.
enum class PrimitiveKind { Linear, Shaped };

[[nodiscard]] std::string_view to_string(PrimitiveKind kind);

/// Point-to-point primitive.
struct LinearPrimitive {
  Lds lds;
  /// A reach to the demonstrated start (goal = first sample), taken first when `entry_first`
  /// and the robot starts farther than `entry_tolerance` from it. For motions learned inside
  /// the surveillance sphere: their object-relative part then comes in from the demonstrated
  /// side, where a straight line from a far start (a tower on another part of the table) cuts
  /// down through the object's side.
  std::optional<Lds> entry;
  bool entry_first = false;
  double entry_tolerance = 0.03;        ///< m; a start this close runs the decay directly
  double entry_angular_tolerance = 0.3; ///< rad
  double max_entry_duration = 30.0;     ///< s
};

/// Shaped primitive: DMPs for position and orientation plus the linear reach that brings the
/// robot to the demonstrated start first, so the DMP never generalises to a far start.
struct ShapedPrimitive {
  Dmp position;
  QuaternionDmp orientation;
  Lds reach;                           ///< goal = demonstrated start
  bool reach_first = true;             ///< false runs the plain DMP from wherever the robot is
  double reach_tolerance = 0.002;      ///< m; closer than this to the start needs no reach
  double reach_angular_tolerance = 0.02;  ///< rad
  double max_reach_duration = 30.0;    ///< s; bounds the reach of an unreachable-in-time start
};

/// Decision rule of classify_motion(). Units: metres and radians.
struct ClassifyOptions {
  double path_tolerance = 0.01;       ///< max distance from the start–goal chord
  double backtrack_tolerance = 0.005; ///< max retreat of progress along the chord
  double angle_tolerance = 0.08;      ///< max geodesic detour of the orientation path
  /// Turns larger than this are shaped: near a half turn the geodesic's sense is ill-defined, so
  /// a point-to-point decay may turn the other way round (into a wrist limit) from a slightly
  /// different start; the demonstrated rotation is kept as a shape instead.
  double max_linear_angle = 2.6;
};

/// What fit_primitive() needs beyond the samples.
struct PrimitiveFitOptions {
  ClassifyOptions classify;
  LdsFitOptions lds;
  DmpConfig dmp;
  DerivativeOptions derivatives;  ///< how DMP fits differentiate the (noisy) samples
  LdsParameters reach;  ///< gains and speed caps of the anti-overshoot reach (goal is set by the fit)
  PrimitiveFitOptions() {
    reach.gain = 4.0;
    reach.angular_gain = 4.0;
    reach.max_speed = 0.3;
    reach.max_angular_speed = 1.0;
    reach.duration = 1.0;
  }
};

/// Point-to-point vs shaped, from the demonstrated samples only.
[[nodiscard]] PrimitiveKind classify_motion(std::span<const Pose> poses, const ClassifyOptions& options = {});

/// A fitted primitive of either family. Copyable value type.
class MotionPrimitive {
 public:
  explicit MotionPrimitive(LinearPrimitive p) : impl_(std::move(p)) {}
  explicit MotionPrimitive(ShapedPrimitive p) : impl_(std::move(p)) {}

  /// Classifies the demonstration and fits the matching family (samples in the object frame).
  /// @throws std::invalid_argument on too few samples or non-increasing times.
  [[nodiscard]] static MotionPrimitive fit(std::span<const double> times, std::span<const Pose> poses,
                                           const PrimitiveFitOptions& options = {});

  [[nodiscard]] PrimitiveKind kind() const;
  /// Final pose of the motion in the object frame.
  [[nodiscard]] Pose goal() const;
  /// Demonstrated duration in seconds (the reach of a shaped primitive not included).
  [[nodiscard]] double nominal_duration() const;

  /// Trajectory in the object frame from `start` (object frame), sampled at `dt`.
  /// `duration` <= 0 means the nominal one; for a shaped primitive it sets the DMP's time scale τ.
  [[nodiscard]] Trajectory generate(const Pose& start, double dt, double duration = 0.0) const;
  /// Same, with start and result in the world/base frame, using the object's current pose.
  [[nodiscard]] Trajectory generate_in_world(const Pose& world_start, const Pose& world_T_object, double dt,
                                             double duration = 0.0) const;

  [[nodiscard]] const LinearPrimitive* linear() const { return std::get_if<LinearPrimitive>(&impl_); }
  [[nodiscard]] const ShapedPrimitive* shaped() const { return std::get_if<ShapedPrimitive>(&impl_); }

 private:
  std::variant<LinearPrimitive, ShapedPrimitive> impl_;
};

/// Text form of a primitive's parameters, exact for every double (shortest round-trip digits).
[[nodiscard]] std::string serialize(const MotionPrimitive& primitive);
/// Inverse of serialize(). @throws std::invalid_argument naming the field that is wrong.
[[nodiscard]] MotionPrimitive deserialize_primitive(std::string_view text);

}  // namespace octamp::motion
