#pragma once
// The two-finger parallel gripper: open, close with a bounded force, and grasp detection.

#include "sim/control/arm_layout.hpp"
#include "sim/world/world.hpp"

namespace octamp::sim {

/// Finger motion limits. The grip force itself is the finger actuators' force limit (20 N).
struct GripperConfig {
  double finger_speed = 0.08;   // m / s of each finger's set point
  double close_target = -0.01;  // set point past closed, so a held object feels the full force
};

/// Drives the finger servos and tells whether something is held. One per World.
class Gripper {
 public:
  explicit Gripper(const Model& model, GripperConfig config = {});

  /// Opens fully (0.11 m between the pads).
  void open();
  /// Opens to a given gap between the pads, metres.
  void openTo(double width);
  /// Closes until the fingers stop on something (or meet).
  void close();
  /// Moves the finger set points; call between World::stepBegin() and stepEnd().
  void update(World& world);

  /// Gap between the pads now, metres.
  [[nodiscard]] double width(const World& world) const;
  /// True once the set points reached their goal and the fingers came to rest.
  [[nodiscard]] bool settled(const World& world) const;
  [[nodiscard]] bool closing() const noexcept { return goal_ < 0.0; }
  /// The body both fingers touch, or -1: the grasped object.
  [[nodiscard]] int graspedBody(const World& world) const;

 private:
  const Model* model_;
  GripperConfig config_;
  ArmLayout layout_;
  double goal_ = 0.055;      // per-finger set point being moved to
  double setpoint_ = 0.055;  // per-finger set point now
  bool initialised_ = false;
};

}  // namespace octamp::sim
