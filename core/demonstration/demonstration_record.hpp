#pragma once
// A recorded demonstration of one symbolic action in context: what the teacher's hand did, what
// the gripper was told, and where the target object (and, for diagnostics, the others) were.

#include <string>
#include <vector>

#include "core/geometry/pose.hpp"
#include "core/motion/gripper_command.hpp"

namespace octamp::demonstration {

using motion::GripperCommand;

/// One time step of a demonstration; poses are in the robot base frame.
struct DemonstrationSample {
  double time = 0.0;                           ///< s, strictly increasing along a record
  Pose end_effector;
  Pose target;                                 ///< the target object's pose at this time
  GripperCommand gripper = GripperCommand::None;  ///< command issued at this sample, if any
};

/// Poses of a non-target object, one per sample; kept for diagnostics, never segmented on.
struct ObjectTrack {
  std::string name;
  std::vector<Pose> poses;
};

/// A whole demonstration. Plain value type; validate() states the invariants.
struct DemonstrationRecord {
  std::string target_object;         ///< e.g. "bottle"
  std::string source;                ///< provenance: who or what demonstrated (e.g. "oracle")
  std::string recorded_at;           ///< ISO-8601 UTC, filled by the recorder
  std::vector<DemonstrationSample> samples;
  std::vector<ObjectTrack> others;
  /// The object both fingers touched at the first sample (one of `others`), or empty: what the
  /// robot's own touch says it carried into the action.
  std::string held_object;

  /// @throws std::invalid_argument naming the first broken invariant: at least two samples,
  /// strictly increasing finite times, unit quaternions, every track as long as the samples, a held object that has a track.
  void validate() const;
  /// The track of `name`, or nullptr.
  [[nodiscard]] const ObjectTrack* track(const std::string& name) const;
  [[nodiscard]] double duration() const { return samples.empty() ? 0.0 : samples.back().time - samples.front().time; }
};

}  // namespace octamp::demonstration
