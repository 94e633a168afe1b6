#pragma once
// What the hand holds, as the robot's own touch tells it: the scene object both finger pads are
// in contact with. Demonstrations record it at their start and replays read it again, so a
// stored motion can be mapped through the grasp the hand has now (core/schema/held_grasp.hpp).

#include <optional>
#include <string>

#include "sim/control/robot.hpp"
#include "sim/scenario/task_scene.hpp"

namespace octamp::sim {

/// The name of the scene object both fingers touch, or empty; never `target` (a schema's
/// target is tracked in its own frame, not carried through it).
[[nodiscard]] std::string heldObject(const TaskScene& scene, const Robot& robot, const World& world,
                                     const std::string& target);

/// The grasp the hand has now on the object it holds, read off the scene.
struct PresentGrasp {
  Pose hand_T_object;    ///< the held object in the TCP frame
  Pose target_T_object;  ///< the held object in the target's frame
  double yaw_symmetry = 0.0;  ///< of the held object's type (target_frame.hpp)
};

/// The present grasp, or nullopt when the hand holds nothing other than `target` (the grasp
/// was lost, or the action starts empty-handed): a replay then plays the motion as stored.
/// `near_yaw` chooses the target's frame among its symmetric ones (targetFrame).
[[nodiscard]] std::optional<PresentGrasp> presentGrasp(const TaskScene& scene, const Robot& robot, const World& world,
                                                       const std::string& target,
                                                       std::optional<double> near_yaw = std::nullopt);

/// Whether the object in the hand (both fingers touch it) rests on something that is not the
/// robot: a part, or another object, pressing against it from below. What a hand lowering an
/// object feels when the object has been set down.
[[nodiscard]] bool heldObjectIsSupported(const Robot& robot, const World& world);

/// Whether the hand, within `within` m of the pose it lowers the held object to, already feels
/// the object set down (heldObjectIsSupported): the one rule the teacher's lowering and a
/// stored set-down both stop by.
[[nodiscard]] bool feltSetDown(const Robot& robot, const World& world, const Eigen::Vector3d& goal, double within);

}  // namespace octamp::sim
