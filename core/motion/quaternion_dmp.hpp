#pragma once
// Orientation DMP on unit quaternions (Ude et al., 2014), sharing the phase and basis of the
// position DMP:  τ ż = α_z (β_z r(g · q⁻¹) − z) + f(x),  q ← Exp(z dt / τ) · q,
// where r(·) is the rotation vector, so the state never leaves the unit sphere.
// The forcing is not rescaled for new goals: per-axis scaling of a rotation vector depends on
// the frame and demonstrated rotations are often near zero about some axis.

#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "core/motion/dmp.hpp"

namespace octamp::motion {

/// Integration state of a running orientation DMP.
struct QuaternionDmpState {
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  Eigen::Vector3d z = Eigen::Vector3d::Zero();  ///< scaled angular velocity τ·ω (world frame)
  double time = 0.0;
};

/// Smoothed orientations with world-frame angular velocity and acceleration at every sample.
struct RotationKinematics {
  std::vector<Eigen::Quaterniond> value;
  std::vector<Eigen::Vector3d> velocity;
  std::vector<Eigen::Vector3d> acceleration;
};

/// The orientation counterpart of estimate_kinematics(): a local quadratic fit of the rotation
/// vectors of q_j·q_i⁻¹ around each sample i (a chart centred on q_i, so no wrap-around).
[[nodiscard]] RotationKinematics estimate_rotation_kinematics(std::span<const double> times,
                                                              std::span<const Eigen::Quaterniond> orientations,
                                                              const DerivativeOptions& options = {});

/// A fitted orientation DMP; see Dmp for the split between learned and per-rollout values.
class QuaternionDmp {
 public:
  /// @throws std::invalid_argument when the weights do not match the basis count or tau <= 0.
  QuaternionDmp(DmpConfig config, Eigen::Quaterniond demo_start, Eigen::Quaterniond demo_goal, double demo_duration,
                DmpWeights weights);

  /// @throws std::invalid_argument with fewer than 3 samples or non-increasing times.
  [[nodiscard]] static QuaternionDmp fit(std::span<const double> times,
                                         std::span<const Eigen::Quaterniond> orientations,
                                         const DmpConfig& config = {}, const DerivativeOptions& derivatives = {});

  /// Advances `state` by dt toward `goal` with precomputed activations.
  void step(QuaternionDmpState& state, const Eigen::Quaterniond& goal, const DmpActivations& a, double tau,
            double dt) const;

  [[nodiscard]] std::vector<Eigen::Quaterniond> rollout(const Eigen::Quaterniond& start,
                                                        const Eigen::Quaterniond& goal, double tau, double dt,
                                                        double duration) const;
  [[nodiscard]] std::vector<Eigen::Quaterniond> rollout(double dt) const {
    return rollout(demo_start_, demo_goal_, demo_duration_, dt, demo_duration_);
  }

  [[nodiscard]] const DmpConfig& config() const { return config_; }
  [[nodiscard]] const PhaseBasis& basis() const { return basis_; }
  [[nodiscard]] const Eigen::Quaterniond& demo_start() const { return demo_start_; }
  [[nodiscard]] const Eigen::Quaterniond& demo_goal() const { return demo_goal_; }
  [[nodiscard]] double demo_duration() const { return demo_duration_; }
  [[nodiscard]] const DmpWeights& weights() const { return weights_; }

 private:
  DmpConfig config_;
  PhaseBasis basis_;
  Eigen::Quaterniond demo_start_;
  Eigen::Quaterniond demo_goal_;
  double demo_duration_ = 1.0;
  DmpWeights weights_;
};

}  // namespace octamp::motion
