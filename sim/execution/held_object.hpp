#pragma once
// What the hand holds, as the robot's own touch tells it: the scene object both finger pads are
// in contact with. Demonstrations record it at their start and replays read it again, so a
// stored motion can be mapped through the grasp the hand has now (core/schema/held_grasp.hpp).

#include <optional>
#include <string>

#include "core/schema/held_grasp.hpp"
#include "sim/control/robot.hpp"
#include "sim/scenario/task_scene.hpp"

namespace octamp::sim {

/// The name of the scene object both fingers touch, or empty; never `target` (a schema's
/// target is tracked in its own frame, not carried through it).
[[nodiscard]] std::string heldObject(const TaskScene& scene, const Robot& robot, const World& world,
                                     const std::string& target);

/// The correction a replay of `held` applies now, or nullopt when the schema began
/// empty-handed or the hand holds nothing it can map through (the grasp was lost): then the
/// motion is replayed as stored and the physics shows what that gives.
[[nodiscard]] std::optional<schema::GraspCorrection> graspCorrection(const TaskScene& scene, const Robot& robot,
                                                                     const World& world, const std::string& target,
                                                                     const std::optional<schema::HeldGrasp>& held,
                                                                     schema::GraspMapping mapping);

}  // namespace octamp::sim
