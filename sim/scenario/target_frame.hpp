#pragma once
// The frame a motion is learned and replayed in: the target object's centre with an
// orientation that carries only what the object's shape makes meaningful. A box looks the
// same every quarter turn and a 12-sided container every 30 degrees, so a frame taken from the
// raw yaw would turn a learned approach direction by a random multiple of the symmetry between
// demonstration and replay. The frame keeps the table's vertical and takes, among the object's
// symmetric yaws, the one nearest the table's x axis: the teacher's approach, expressed in it,
// comes back along the same side of the table (to within the object's own turn) under the
// realiser's +-15 degree yaw jitter. Tilt is dropped too: an upside-down cup keeps the table's
// vertical as its frame's z, so "above the object" means above it. A table part's frame is the
// centre of its top surface.

#include <optional>
#include <string>

#include "sim/scenario/task_scene.hpp"

namespace octamp::sim {

/// Yaw symmetry of a scenario object type, radians: boxes pi/2, the 12-sided containers pi/6.
[[nodiscard]] double yawSymmetry(const std::string& type);

/// World pose of the target frame of `name` (an object or a table part of the scene): among the
/// object's symmetric yaws the one nearest `near_yaw` (rad, world), or nearest the table's x axis
/// without it. A replay passes its demonstration's frame yaw (schema::Schema::frame_yaw), so the
/// two frames differ by at most half a symmetry step rather than a whole one: both taken nearest
/// the table's x, a cup jittered by +14 degrees in one scene and -14 in the other gets frames
/// 28 degrees apart, and the learned approach comes back turned by about that much.
/// @throws scenario::ScenarioError when the name is neither.
[[nodiscard]] Pose targetFrame(const TaskScene& scene, const World& world, const std::string& name,
                               std::optional<double> near_yaw = std::nullopt);

/// The world yaw of a frame yaw given in the robot base frame (as schema::Schema::frame_yaw is).
[[nodiscard]] std::optional<double> worldYaw(const World& world, std::optional<double> base_yaw);

/// Pose of the robot base (the frame demonstrations and primitives are expressed in).
[[nodiscard]] Pose robotBase(const World& world);

}  // namespace octamp::sim
