#pragma once
// Time-stamped Cartesian pose sequences produced by motion primitives.

#include <vector>

#include "core/geometry/pose.hpp"

namespace octamp::motion {

/// One sample of a trajectory: time in seconds from the start of the motion and a pose.
struct TrajectoryPoint {
  double time = 0.0;
  Pose pose;
};

/// Samples in increasing time; the frame is the one the producer documents (object or base).
using Trajectory = std::vector<TrajectoryPoint>;

/// Maps a trajectory expressed in an object's frame into the world/base frame using the object's
/// current pose, so a motion learned relative to an object follows it when it has moved.
[[nodiscard]] inline Trajectory to_world(const Trajectory& in_object, const Pose& world_T_object) {
  Trajectory out;
  out.reserve(in_object.size());
  for (const auto& p : in_object) out.push_back({p.time, world_T_object * p.pose});
  return out;
}

}  // namespace octamp::motion
