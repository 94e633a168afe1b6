#pragma once
// The learner's side of kinesthetic teaching: while the teacher moves the arm, the robot
// records what its own sensors show at every control step (the TCP and the target frame in
// the base frame, the gripper commands as the finger drive sees them, the other objects).
// The recorder knows nothing of how the teacher decides; the teacher knows nothing of it.

#include <optional>
#include <string>

#include "core/demonstration/demonstration_record.hpp"
#include "sim/control/robot.hpp"
#include "sim/scenario/task_scene.hpp"

namespace octamp::sim {

/// Records one demonstration around `target` (an object or a table part of the scene).
class DemonstrationRecorder {
 public:
  DemonstrationRecorder(const TaskScene& scene, const Robot& robot, std::string target, std::string source);

  /// Takes one sample of `world`; call after every physics step.
  void sample(const World& world);
  /// The record so far (validated). @throws std::invalid_argument when it breaks an invariant.
  [[nodiscard]] demonstration::DemonstrationRecord finish() const;

 private:
  const TaskScene* scene_;
  const Robot* robot_;
  demonstration::DemonstrationRecord record_;
  bool was_closing_ = false;
  std::optional<Pose> base_inv_;
};

}  // namespace octamp::sim
