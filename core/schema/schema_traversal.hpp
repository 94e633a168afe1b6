#pragma once
// Run-time side of a schema (paper Sec. III-C): traversal to the active leaf given the true
// conditions, emphasis from the robot–object distance, and an execution monitor that preempts
// when the target object is gone or out of reach, leaving the post-condition unset.

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "core/geometry/pose.hpp"
#include "core/schema/behaviour.hpp"

namespace octamp::schema {

/// Outcome of one traversal.
enum class TraversalStatus {
  Active,   ///< `leaf` is the segment to execute now
  Done,     ///< the root's post-conditions hold
  Blocked,  ///< not done, yet no released leaf: nothing can run
};

/// Result of traverse(); `leaf` points into the traversed schema and is null unless Active.
struct TraversalResult {
  TraversalStatus status = TraversalStatus::Blocked;
  const Behaviour* leaf = nullptr;
};

/// Descends from the root through released, not-yet-done children — the most emphasised first,
/// ties in demonstrated order — to the first leaf that can run. A node is done when it has
/// post-conditions and all hold; released when all its releasers hold. Allocation-free.
[[nodiscard]] TraversalResult traverse(const Behaviour& root, const ConditionSet& truths);
[[nodiscard]] inline TraversalResult traverse(const Schema& schema, const ConditionSet& truths) {
  return traverse(schema.root, truths);
}

/// Inverse distance squashed to [0, 1]: scale / (scale + d); 1 at contact, ½ at d = scale.
[[nodiscard]] double emphasis_from_distance(double distance, double scale);

/// A seen object: its name and pose in the robot base frame.
struct ObjectObservation {
  std::string_view name;
  Pose pose;
};

/// Parameters of SchemaExecution. Metres.
struct ExecutionConfig {
  double emphasis_scale = 0.2;         ///< distance at which emphasis is ½ (the sphere radius)
  Eigen::Vector3d reach_centre = Eigen::Vector3d::Zero();  ///< robot base origin in the base frame
  double reach_radius = 1.2;           ///< targets farther from reach_centre are out of reach
};

/// State of a running schema.
enum class ExecutionStatus { Running, Succeeded, Preempted, Blocked };

/// Why a schema was preempted.
enum class PreemptionCause { None, ObjectLost, OutOfReach };

[[nodiscard]] const char* to_string(ExecutionStatus s);
[[nodiscard]] const char* to_string(PreemptionCause c);

/// Executes one schema: owns a copy of it (the emphasis is run-time state) and the set of
/// conditions it has established. The caller ticks it once per control step, runs the active
/// leaf's primitive, and calls complete_active_leaf() when that motion has finished.
class SchemaExecution {
 public:
  explicit SchemaExecution(Schema schema, ExecutionConfig config = {}, ConditionSet initial = {});

  /// Updates emphasis from the hand–object distances, preempts if the target is missing or out
  /// of reach, then traverses. Once Preempted or Succeeded the status no longer changes.
  ExecutionStatus tick(const Pose& end_effector, std::span<const ObjectObservation> seen);

  /// Sets the active leaf's post-conditions (sj.done, and for sJ the schema's post-condition).
  /// @throws std::logic_error unless the last tick returned Running.
  void complete_active_leaf();

  [[nodiscard]] ExecutionStatus status() const { return status_; }
  [[nodiscard]] PreemptionCause cause() const { return cause_; }
  /// The leaf to execute; null unless Running. Valid until the next tick or complete call.
  [[nodiscard]] const Behaviour* active_leaf() const;
  [[nodiscard]] const ConditionSet& conditions() const { return truths_; }
  [[nodiscard]] const Schema& schema() const { return schema_; }

 private:
  Schema schema_;
  ExecutionConfig config_;
  ConditionSet truths_;
  ExecutionStatus status_ = ExecutionStatus::Running;
  PreemptionCause cause_ = PreemptionCause::None;
  // child indices from the root to the active leaf; indices, not a pointer, so that copies and
  // moves of the execution stay valid
  std::vector<std::size_t> active_path_;
  bool has_active_ = false;
};

}  // namespace octamp::schema
