#pragma once
// What the hand held when a schema's demonstration began, and how a replay maps the stored
// motion through the grasp the hand has now.
//
// A schema's trajectories are the TCP's, in the target's frame. While the hand carries an
// object, what matters physically is where the *object* goes; the TCP only follows from the
// grasp. A cup taken from another side corridor (the teacher picks the corridor from where the
// neighbours stand) or at another height on its wall is held by a different hand-to-object
// transform, and replaying the demonstrated TCP path then asks the arm to swing the cup round
// its own axis while carrying it (not reachable: the controller allows no joint-space detour
// with a load) and puts the cup down at another height. Mapping the path through the present
// grasp makes the object retrace the demonstrated object path instead, with the hand wherever
// it now holds it.

#include <optional>
#include <string>
#include <string_view>

#include "core/geometry/pose.hpp"

namespace octamp::schema {

/// The grasp at the first sample of a demonstration: the held object's pose in the TCP frame,
/// and the object's pose in the target frame then. Value type.
struct HeldGrasp {
  Pose hand_T_object;
  Pose target_T_object;

  /// Exact equality of every number (what a stored grasp must read back as).
  friend bool operator==(const HeldGrasp& a, const HeldGrasp& b);
};

/// How a replay maps a stored motion through the present grasp.
enum class GraspMapping {
  /// The TCP path as stored (the hand goes where the demonstration's went).
  Hand,
  /// The held object retraces the demonstrated object path, up to its symmetry; the hand
  /// follows from the grasp it has.
  Object,
  /// As Object, with the whole motion first turned about the target's vertical by the turn
  /// between the demonstrated and the present side approach: the demonstrated motion performed
  /// from the side the hand now holds the object by, as the teacher would have performed it.
  TurnedObject,
};

/// A replay's map of the stored motion: the controller is sent `frame * turn * P(t) * grasp`,
/// P(t) being the stored TCP path in the target frame `frame`.
struct GraspCorrection {
  Pose turn;   ///< a rotation about the target frame's z (identity unless TurnedObject)
  Pose grasp;  ///< the constant right factor D
};

/// The correction that maps the demonstrated motion through the grasp the hand has now.
/// The held object then follows `turn * demonstrated object path * S`, S being the turn about
/// the object's own z (a multiple of `yaw_symmetry`; none when 0) that best matches its present
/// orientation, so the hand starts where it is.
/// @param demonstrated the grasp stored with the schema.
/// @param hand_T_object_now the held object in the TCP frame now.
/// @param target_T_object_now the held object in the target frame now.
[[nodiscard]] GraspCorrection grasp_correction(const HeldGrasp& demonstrated, const Pose& hand_T_object_now,
                                               const Pose& target_T_object_now, double yaw_symmetry,
                                               GraspMapping mapping = GraspMapping::Object);

/// 14 numbers in one line: both poses as x y z qw qx qy qz, exact to the bit (%.17g).
[[nodiscard]] std::string serialize(const HeldGrasp& grasp);
/// @throws std::invalid_argument naming what is wrong (count, a non-finite number, a quaternion
/// that is not of unit length).
[[nodiscard]] HeldGrasp parse_held_grasp(std::string_view text);

}  // namespace octamp::schema
