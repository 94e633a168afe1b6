#pragma once
// Cartesian motion of the arm: a pose target for the tool centre point (TCP), reached by
// damped-least-squares IK on MuJoCo's Jacobians feeding a joint impedance with gravity
// compensation that writes the arm's torque actuators.

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/control/arm_kinematics.hpp"
#include "sim/control/arm_layout.hpp"
#include "sim/control/scratch_data.hpp"
#include "sim/world/geometry.hpp"
#include "sim/world/world.hpp"

namespace octamp::sim {

/// Outcome of a Cartesian motion so far.
enum class MotionStatus {
  Moving,        ///< on its way
  Reached,       ///< TCP within tolerance of the target and at rest
  NotReachable,  ///< IK converged as far as joint limits allow, still away from the target
  Blocked,       ///< the arm cannot follow its reference: something is in the way
};

[[nodiscard]] const char* toString(MotionStatus status);

/// Gains and limits of the controller; units SI, angles in radians.
struct ControllerConfig {
  JointVector stiffness{900.0, 900.0, 600.0, 600.0, 250.0, 150.0, 80.0};  // N m / rad
  JointVector damping{60.0, 60.0, 35.0, 35.0, 12.0, 7.0, 3.5};            // N m s / rad
  JointVector max_joint_speed{1.5, 1.5, 1.8, 1.8, 2.2, 2.5, 2.5};         // rad / s
  double max_linear_speed = 0.25;        // m / s of the TCP reference
  double max_angular_speed = 1.2;        // rad / s of the TCP reference
  double acceleration = 1.0;             // m / s^2 of the reference's speed profile
  double ik_damping = 0.03;              // lambda of damped least squares
  double nullspace_gain = 2.0;           // 1 / s, pull towards the posture
  double limit_margin = 0.03;            // rad kept from each joint limit
  double limit_zone = 0.35;              // rad from a limit where the null space pushes back
  // |q| the IK keeps each joint within besides its mechanical limit: the arm's own links meet
  // beyond it (self-collision is on). A6: the flange reaches link 5 at |A6| = 105 degrees
  // (models/robot/lwr4_self_contact.xml), so the IK works inside 100 degrees and spends the
  // redundant elbow on a posture that does not fold the wrist onto the forearm.
  JointVector self_contact_range{3.2, 3.2, 3.2, 3.2, 3.2, 1.745, 3.2};
  // null-space rest posture: elbow up, tool pointing down over the table centre
  JointVector posture{0.0, 0.6, 0.0, -1.5, 0.0, 1.0, 0.0};
  double position_tolerance = 0.002;     // m, for Reached
  double orientation_tolerance = 0.015;  // rad, for Reached
  double settle_speed = 0.03;            // rad / s, all arm joints below it for Reached
  double blocked_distance = 0.02;        // m between reference and actual TCP
  double blocked_time = 0.3;             // s the deviation must last
  double unreachable_time = 0.5;         // s without IK progress at the target
  double stuck_time = 1.0;               // s at rest away from a reached reference: blocked too
  int ik_restarts = 48;                  // random starts of the configuration search
  double detour_speed = 0.5;             // peak joint speed of a detour, fraction of max_joint_speed
  double detour_check_step = 0.05;       // rad of joint travel between collision checks of a detour
  double detour_clearance = 0.002;       // m of penetration a detour's path may show (touching is fine)
};

/// The scene a kinematic rehearsal checks the arm's path against. MuJoCo's collision detection
/// runs on the controller's scratch data with the scene as `world` has it and the arm at the
/// rehearsed reference; the objects stay where they are, so a configuration that presses into
/// one is where the real arm would strike it.
struct RehearsalScene {
  const World* world = nullptr;
  /// bodies the robot (and what it carries) must not press into: the other objects, the table
  std::vector<int> obstacles;
  /// the body the hand closes on at target index `grasped_at` (-1: none). Before that it is an
  /// obstacle like the others (the fingers may touch it, not push it); from there it is carried:
  /// it moves with the reference's TCP and its own contacts with the obstacles count.
  int grasped = -1;
  std::size_t grasped_at = std::numeric_limits<std::size_t>::max();
  bool carried = false;  ///< `grasped` is in the hand from the start (a schema learned holding it)
  /// whether the carried body's own contacts count (false: once the hand holds it, only what
  /// the robot's links press into does)
  bool carried_strikes = true;
  int check_every = 4;     ///< targets between checks (4 control steps: 5 mm at 0.25 m/s)
  double clearance = 0.003;  ///< m of overlap that is still touching
};

/// Where a rehearsal would press the arm, or what it carries, into an obstacle.
struct RehearsalStrike {
  int body = -1;       ///< the obstacle
  int by = -1;         ///< the robot's or the carried body that presses into it
  double depth = 0.0;  ///< m of overlap
  std::size_t at = 0;  ///< index of the target the reference was moving to
};

/// A rehearsal's outcome: the IK residual left (as `rehearse` returns it) and the first strike.
struct RehearsalResult {
  double residual = 0.0;
  std::optional<RehearsalStrike> strike;
};

/// Cartesian controller of the LWR IV. One per World; it owns a scratch mjData for IK, so the
/// reference trajectory never depends on how well the arm tracks it (impedance behaviour).
/// The reference moves in a straight line; when that line stalls short of the target (a joint
/// limit or the elbow on an unfavourable branch in the way), the controller searches for a joint
/// configuration that reaches the target (multi-start damped least squares on the scratch
/// data) whose straight joint-space path from the reference presses the arm into nothing (the
/// scene as it is, checked along the path), and moves there in joint space. Only a target that
/// no such configuration inside the working range reaches is NotReachable.
class CartesianController {
 public:
  CartesianController(const Model& model, ControllerConfig config = {});

  /// Makes the current measured posture the reference and holds it.
  void holdCurrent(const World& world);
  /// New TCP target in world coordinates; the reference moves there in a straight line.
  void setTarget(const Pose& world_T_tcp);
  /// New TCP target given in a frame (e.g. an object's pose): world_T_frame * frame_T_tcp.
  void setTarget(const Pose& world_T_frame, const Pose& frame_T_tcp);
  /// Changes the reference's speed limits (m/s, rad/s), e.g. for a slow pour.
  void setSpeedLimits(double linear, double angular) {
    config_.max_linear_speed = linear;
    config_.max_angular_speed = angular;
  }
  /// Changes the null-space rest posture (e.g. one suited to side grasps).
  void setPosture(const JointVector& posture) { config_.posture = posture; }
  /// Moves the reference to the joint configuration `q` in joint space (the detours' smoothstep
  /// at detour_speed), then holds the pose it reaches there; Reached once the arm has settled.
  /// Only when the straight joint-space path is free in the scene as it is now; returns false,
  /// changing nothing, when it is not.
  bool moveJointsTo(const World& world, const JointVector& q);
  /// Allows or forbids joint-space detours. A detour does not keep the hand's orientation or
  /// check its path for collisions, so Robot forbids them while the gripper holds an object
  /// (a held bottle would tilt and spill); a stalled straight line is then NotReachable.
  void setDetoursAllowed(bool allowed) { detours_allowed_ = allowed; }
  [[nodiscard]] bool detoursAllowed() const noexcept { return detours_allowed_; }
  /// Computes and writes the arm torques; call between World::stepBegin() and stepEnd().
  void update(World& world);

  [[nodiscard]] MotionStatus status() const noexcept { return status_; }
  [[nodiscard]] const Pose& target() const noexcept { return target_; }
  /// The reference pose the TCP is being pulled to at this instant.
  [[nodiscard]] const Pose& commanded() const noexcept { return commanded_; }
  [[nodiscard]] const JointVector& referenceJoints() const noexcept { return q_ref_; }
  /// The joints whose reference stands within `within` rad of where the IK clamps it (the
  /// working range less limit_margin), as "A7 at 2.937 of 2.967 rad" (the mechanical limit of the
  /// working range), comma-separated; empty when none. What holds a NotReachable arm back.
  [[nodiscard]] std::string jointsAtLimit(double within = 0.01) const;
  [[nodiscard]] const ArmLayout& layout() const noexcept { return layout_; }
  [[nodiscard]] const ControllerConfig& config() const noexcept { return config_; }
  /// Measured TCP pose.
  [[nodiscard]] Pose tcpPose(const World& world) const { return world.sitePose(layout_.tcp_site); }

  /// TCP pose of a joint configuration (forward kinematics on the scratch data).
  [[nodiscard]] Pose forwardKinematics(const JointVector& q);

  /// A kinematic rehearsal of a motion: runs the reference this controller tracks with (the
  /// IK step, joint and speed limits included; no physics, no detours) from where it is now
  /// through `world_targets`, one per step of `dt`, settling `settle` s at each pose flagged in
  /// `stops`; returns the largest IK residual left at a stop or the end (m + 0.1 m/rad, as the
  /// NotReachable test measures it). The controller is left exactly as it was. A rehearsal
  /// whose residual reaches `give_up_at` at a stop ends there and returns it: a caller keeping
  /// the best of several motions learns all it needs (the rest could only make it worse).
  [[nodiscard]] double rehearse(const std::vector<Pose>& world_targets, const std::vector<bool>& stops, double dt,
                                double settle, double give_up_at = std::numeric_limits<double>::infinity());
  /// The same rehearsal (the same residual, to the bit) checked against `scene` as it goes,
  /// up to the first strike; a pair already overlapping where the arm stands now is not one
  /// (what the hand holds or rests on). The controller is left exactly as it was.
  [[nodiscard]] RehearsalResult rehearse(const std::vector<Pose>& world_targets, const std::vector<bool>& stops,
                                         double dt, double settle, const RehearsalScene& scene,
                                         double give_up_at = std::numeric_limits<double>::infinity());
  /// Whether `body` is a link of the arm or the gripper.
  [[nodiscard]] bool isRobotBody(int body) const {
    return body >= 0 && static_cast<std::size_t>(body) < on_robot_.size() && on_robot_[static_cast<std::size_t>(body)];
  }

 private:
  // TCP pose and 6 x 7 Jacobian (linear rows first) at q, on the scratch data
  Pose kinematics(const JointVector& q, Eigen::Matrix<double, 6, kArmJoints>* jacobian);
  void advanceCommand(double dt);
  void solveIkStep(double dt);
  void updateStatus(const World& world, double dt);
  // a configuration within the working range whose TCP is at `target` (1e-4 m, 1e-3 rad),
  // the one nearest to the reference; nullopt when none of the starts converges
  std::optional<JointVector> searchConfiguration(const World& world, const Pose& target);
  // a new motion's command starts at the reference, its progress counters from zero
  void beginMotion();
  // begins a joint-space move of the reference from where it is to q
  void startDetour(const JointVector& q);
  // true when moving the arm from `from` to `to` in a straight joint-space line presses it
  // into nothing (the scene as in `world`, sampled every detour_check_step of joint travel)
  bool pathIsFree(const World& world, const JointVector& from, const JointVector& to);
  void advanceDetour(double dt);
  double rehearseImpl(const std::vector<Pose>& world_targets, const std::vector<bool>& stops, double dt,
                      double settle, double give_up_at, const RehearsalScene* scene, std::optional<RehearsalStrike>* strike);

  const Model* model_;
  ControllerConfig config_;
  ArmLayout layout_;
  std::vector<bool> on_robot_;  // per body: part of the arm or gripper
  // the scene model as the contact checks need it: the geoms of bodies that can be neither
  // the robot, nor an object it presses or carries, nor a fixed part (the water beads: they
  // never meet the robot) left out of collision detection, most of a pouring scene's pairs
  std::shared_ptr<const mjModel> check_model_;
  JointVector lower_{};  // working range: mechanical limits narrowed by self_contact_range
  JointVector upper_{};
  ScratchData scratch_;
  // the IK's kinematics on the robot alone when the scene's robot is the standard one (the
  // same numbers, a fraction of the work); nullopt: on scratch_
  std::optional<ArmKinematics> arm_kinematics_;
  // MuJoCo writes Jacobians row-major, 3 x nv; allocated once so the loop does not allocate
  JacobianRows jacp_;
  JacobianRows jacr_;

  JointVector q_ref_{};
  JointVector qd_ref_{};
  Pose target_;
  Pose commanded_;
  Pose reference_tcp_;     // forward kinematics of q_ref_
  double speed_ = 0.0;     // current speed of the reference along its path
  bool command_at_target_ = true;
  bool initialised_ = false;
  bool rebase_ = false;  // restart the reference at the measured arm on the next update
  MotionStatus status_ = MotionStatus::Reached;
  double blocked_for_ = 0.0;
  double stalled_for_ = 0.0;
  double stuck_for_ = 0.0;
  double best_residual_ = 0.0;
  double residual_ = 0.0;
  // joint-space detour towards a configuration found by searchConfiguration
  bool detours_allowed_ = true;
  bool detour_tried_ = false;  // once per target
  bool in_detour_ = false;
  JointVector detour_from_{};
  JointVector detour_to_{};
  double detour_elapsed_ = 0.0;
  double detour_duration_ = 0.0;
};

/// `status` as a failure names it: a NotReachable arm with what holds it back, as
/// "not reachable (A7 at 2.937 of 2.967 rad)", when a joint stands at its limit.
[[nodiscard]] std::string explainStatus(const CartesianController& arm, MotionStatus status);

/// Sets a controller's Cartesian speed limits for as long as it lives and puts back the ones it
/// found, however the scope is left (a motion that fails returns early, a bad request throws).
class ScopedSpeedLimits {
 public:
  ScopedSpeedLimits(CartesianController& arm, double linear, double angular)
      : arm_(arm), linear_(arm.config().max_linear_speed), angular_(arm.config().max_angular_speed) {
    arm_.setSpeedLimits(linear, angular);
  }
  ~ScopedSpeedLimits() { arm_.setSpeedLimits(linear_, angular_); }
  ScopedSpeedLimits(const ScopedSpeedLimits&) = delete;
  ScopedSpeedLimits& operator=(const ScopedSpeedLimits&) = delete;

 private:
  CartesianController& arm_;
  double linear_;
  double angular_;
};

}  // namespace octamp::sim
