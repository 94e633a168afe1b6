#pragma once
// The robot as the teacher and the experiments drive it: arm controller and gripper stepped
// together with the world, plus blocking helpers for scripted motions.

#include <functional>
#include <optional>

#include "sim/control/cartesian_controller.hpp"
#include "sim/control/gripper.hpp"

namespace octamp::sim {

/// Result of a blocking motion: final status and the simulated time it took.
struct MotionResult {
  MotionStatus status = MotionStatus::Moving;  // Moving here means the timeout ran out
  double duration = 0.0;                       // s of simulated time
};

/// Arm and gripper of one World, stepped in lock-step with it. Deterministic: the same calls on
/// the same state give bit-identical trajectories (no clocks, no threads, no randomness).
class Robot {
 public:
  explicit Robot(const Model& model, ControllerConfig arm = {}, GripperConfig gripper = {});

  /// One physics step with both controllers in the loop. @throws DivergenceError.
  void step(World& world);
  /// Steps for `seconds` of simulated time.
  void wait(World& world, double seconds);
  /// Moves the TCP to a world pose; returns when reached, not reachable, blocked or timed out.
  MotionResult moveTo(World& world, const Pose& world_T_tcp, double timeout = 10.0);
  /// Closes the gripper until the fingers stop; returns the grasped body or -1.
  int grasp(World& world, double timeout = 2.0);
  /// Opens the gripper to `width` (fully when negative) and waits until the fingers stop.
  void release(World& world, double width = -1.0, double timeout = 2.0);
  /// Whether the arm's shoulder is bent the other way from its rest posture's (A2 on the other
  /// side of zero): the redundant arm reaches most poses so too, and joint-space detours end
  /// there, but the straight-line motions that follow run A1 into its limit.
  [[nodiscard]] bool shoulderBentBack(const World& world) const;
  /// Whether the wrist is flipped against its rest posture's (A6 on the other side of zero): the
  /// spherical wrist reaches every hand orientation both ways (A5 and A7 half a turn round), and
  /// a motion learned on one branch, replayed from the other, runs A2 or A7 into its limit.
  [[nodiscard]] bool wristFlipped(const World& world) const;
  /// When an arm with an empty hand is sent back to its rest posture before an action.
  enum class RestReturn { Never, ShoulderBentBack, OffRestBranch, Always };
  /// An empty hand on an arm `when` says is off its rest posture is brought to the rest posture
  /// in joint space, when that path is free (CartesianController::moveJointsTo); returns whether
  /// it was.
  bool returnToRestPosture(World& world, RestReturn when = RestReturn::ShoulderBentBack, double timeout = 15.0);

  /// Called after every step, e.g. to record a demonstration.
  void setObserver(std::function<void(const World&)> observer) { observer_ = std::move(observer); }

  [[nodiscard]] CartesianController& arm() noexcept { return arm_; }
  [[nodiscard]] const CartesianController& arm() const noexcept { return arm_; }
  [[nodiscard]] Gripper& gripper() noexcept { return gripper_; }
  [[nodiscard]] const Gripper& gripper() const noexcept { return gripper_; }

 private:
  CartesianController arm_;
  Gripper gripper_;
  std::function<void(const World&)> observer_;
};

/// Sets the arm joints to `q` (and the fingers open) at rest, e.g. before a run.
void setArmConfiguration(World& world, const ArmLayout& layout, const JointVector& q,
                         double finger_opening = 0.055);

}  // namespace octamp::sim
