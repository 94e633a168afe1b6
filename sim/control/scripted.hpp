#pragma once
// Hand-written pick-and-place motions through the Cartesian interface: what the tests and
// benchmarks use to show the cell works, and a starting point for the teaching oracle.
// Objects are held by contact and friction only.

#include <string>
#include <string_view>

#include "sim/control/robot.hpp"

namespace octamp::sim {

/// Outcome of a scripted motion; `failure` says which phase went wrong and how.
struct ScriptResult {
  bool ok = true;
  std::string failure;
};

/// Tool orientation pointing straight down with the pinch axis at `yaw` about world z.
[[nodiscard]] Eigen::Quaterniond topDownOrientation(double yaw);
/// Tool orientation pointing horizontally along `approach_yaw` (angle of the approach direction
/// in the world xy plane), pinch axis horizontal.
[[nodiscard]] Eigen::Quaterniond sideOrientation(double approach_yaw);
/// Yaw of an object's face normal closest to `hint` (objects with `symmetry` radian symmetry).
[[nodiscard]] double nearestSymmetricYaw(const Pose& object, double hint, double symmetry);

/// Heights and clearances of the scripted motions, metres.
struct ScriptConfig {
  double approach_height = 0.12;  // above the grasp pose before descending
  double lift_height = 0.15;      // how far the object is lifted before transfer
  double release_width = 0.09;    // pad gap when letting go of a box
  double side_retreat = 0.10;     // how far the gripper backs off after a side place
  double timeout = 8.0;           // s per Cartesian motion
};

/// Picks `object` from above (boxes), pinching two opposite faces.
ScriptResult pickFromTop(World& world, Robot& robot, std::string_view object, const ScriptConfig& config = {});
/// Carries the held object and sets it down so its centre ends at `centre` (world), from above.
ScriptResult placeFromTop(World& world, Robot& robot, const Eigen::Vector3d& centre,
                          const ScriptConfig& config = {});
/// Picks an upright container by its side, approaching along `approach_yaw`, pads at `height`
/// above its bottom.
ScriptResult pickFromSide(World& world, Robot& robot, std::string_view object, double approach_yaw,
                          double height, const ScriptConfig& config = {});
/// Sets the held container down upright with its bottom centre at `base` (world), then backs off.
ScriptResult placeFromSide(World& world, Robot& robot, const Eigen::Vector3d& base,
                           const ScriptConfig& config = {});

/// How a held bottle is emptied into a cup.
struct PourConfig {
  double tilt = 2.0;              // rad the bottle turns from upright
  double mouth_clearance = 0.03;  // m from the cup's rim up to the bottle's mouth at full tilt
  double lead = 0.04;             // m the mouth stays short of the cup's axis: the stream carries on
  double angular_speed = 0.5;     // rad / s while tilting
  double pour_time = 2.0;         // s held at full tilt
  double bottle_height = 0.20;    // m from the bottle's bottom to its mouth
};

/// Tilts the bottle held by a side grasp about the pinch axis so its mouth ends above the cup,
/// waits, and turns it upright again. The tilt goes towards the cup along the hand's approach.
ScriptResult pourInto(World& world, Robot& robot, std::string_view cup, const PourConfig& pour = {},
                      const ScriptConfig& config = {});

}  // namespace octamp::sim
