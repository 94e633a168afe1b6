#pragma once
// Discrete dynamic movement primitives (Ijspeert et al., 2013) for Cartesian position:
//   τ ż = α_z (β_z (g − y) − z) + k ⊙ f(x),   τ ẏ = z,   τ ẋ = −α_x x,
// with f a normalised mixture of Gaussians over the phase x, fitted to a demonstration by
// locally weighted regression, and k the per-axis ratio of new to demonstrated amplitude.

#include <span>
#include <vector>

#include <Eigen/Core>

namespace octamp::motion {

/// Upper bound on basis functions; lets activations and weights live on the stack.
inline constexpr int kMaxDmpBasis = 100;

using DmpActivations = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDmpBasis, 1>;
using DmpWeights = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxDmpBasis>;

/// Shape parameters shared by the position and the orientation DMP. Defaults are the usual
/// critically damped choice (β_z = α_z / 4) with the phase at 1 % after the nominal duration.
struct DmpConfig {
  int basis_count = 50;
  double alpha_z = 25.0;
  double beta_z = 6.25;
  double alpha_x = 4.6;
  double regularization = 1e-10;   ///< ridge term of the per-basis regression
  double amplitude_epsilon = 0.02; ///< m; a demonstrated axis moving less keeps k = 1

  friend bool operator==(const DmpConfig&, const DmpConfig&) = default;
};

/// How a fit estimates velocity and acceleration from demonstrated samples. Second finite
/// differences multiply sensor noise by 1/dt² (0.1 mm at 500 Hz becomes 50 m/s²), so fits use
/// Gaussian-weighted local quadratic regression instead (Savitzky–Golay for any sampling).
struct DerivativeOptions {
  double smoothing_sigma = 0.02;  ///< s, kernel width; 0 = plain finite differences
};

/// Smoothed values and their first two time derivatives at every sample.
struct Kinematics {
  std::vector<Eigen::Vector3d> value;
  std::vector<Eigen::Vector3d> velocity;
  std::vector<Eigen::Vector3d> acceleration;
};

/// Local quadratic fit around each sample over ±3σ (finite differences where the window holds
/// fewer than three samples, or when σ = 0).
[[nodiscard]] Kinematics estimate_kinematics(std::span<const double> times, std::span<const Eigen::Vector3d> values,
                                             const DerivativeOptions& options = {});

/// Gaussian basis functions over the canonical phase, centred at even times of the motion.
class PhaseBasis {
 public:
  /// @throws std::invalid_argument unless 2 <= config.basis_count <= kMaxDmpBasis and α_x > 0.
  explicit PhaseBasis(const DmpConfig& config);

  /// Phase at time `t` of a motion of duration `tau` (closed form, no integration drift).
  [[nodiscard]] double phase(double t, double tau) const;
  /// Fills `out` with the raw Gaussians ψ_i(x). Allocation-free.
  void gaussians(double x, DmpActivations& out) const;
  /// Fills `out` with ψ_i(x)·x / Σψ(x), so that forcing = weights · out. Allocation-free.
  void activations(double x, DmpActivations& out) const;

  [[nodiscard]] int size() const { return static_cast<int>(centers_.size()); }

 private:
  double alpha_x_ = 0.0;
  DmpActivations centers_;
  DmpActivations widths_;
};

/// Integration state of a running position DMP.
struct DmpState {
  Eigen::Vector3d y = Eigen::Vector3d::Zero();  ///< position
  Eigen::Vector3d z = Eigen::Vector3d::Zero();  ///< scaled velocity τ·ẏ
  double time = 0.0;
};

/// A fitted position DMP: what it learned (weights, demonstrated start/goal/duration) is fixed;
/// each rollout chooses its own start, goal and duration.
class Dmp {
 public:
  /// @throws std::invalid_argument when the weights do not match the basis count or tau <= 0.
  Dmp(DmpConfig config, Eigen::Vector3d demo_start, Eigen::Vector3d demo_goal, double demo_duration, DmpWeights weights);

  /// Fits the forcing term to a demonstration (times in s, need not be uniform); start and
  /// goal are the smoothed first and last positions.
  /// @throws std::invalid_argument with fewer than 3 samples or non-increasing times.
  [[nodiscard]] static Dmp fit(std::span<const double> times, std::span<const Eigen::Vector3d> positions,
                               const DmpConfig& config = {}, const DerivativeOptions& derivatives = {});

  /// Per-axis forcing scale for a motion from `start` to `goal` (see DmpConfig).
  [[nodiscard]] Eigen::Vector3d amplitude_scale(const Eigen::Vector3d& start, const Eigen::Vector3d& goal) const;
  /// Forcing term for precomputed activations and an amplitude scale.
  [[nodiscard]] Eigen::Vector3d forcing(const DmpActivations& a, const Eigen::Vector3d& scale) const {
    return scale.cwiseProduct(weights_ * a);
  }
  /// Advances `state` by dt toward `goal`, duration `tau`, with the given activations (semi-implicit Euler).
  void step(DmpState& state, const Eigen::Vector3d& goal, const Eigen::Vector3d& scale, const DmpActivations& a,
            double tau, double dt) const;

  /// Positions at t = 0, dt, …, duration for a motion of nominal duration `tau`.
  [[nodiscard]] std::vector<Eigen::Vector3d> rollout(const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                                                     double tau, double dt, double duration) const;
  /// Reproduction: demonstrated start, goal and duration.
  [[nodiscard]] std::vector<Eigen::Vector3d> rollout(double dt) const {
    return rollout(demo_start_, demo_goal_, demo_duration_, dt, demo_duration_);
  }

  [[nodiscard]] const DmpConfig& config() const { return config_; }
  [[nodiscard]] const PhaseBasis& basis() const { return basis_; }
  [[nodiscard]] const Eigen::Vector3d& demo_start() const { return demo_start_; }
  [[nodiscard]] const Eigen::Vector3d& demo_goal() const { return demo_goal_; }
  [[nodiscard]] double demo_duration() const { return demo_duration_; }
  [[nodiscard]] const DmpWeights& weights() const { return weights_; }

 private:
  DmpConfig config_;
  PhaseBasis basis_;
  Eigen::Vector3d demo_start_;
  Eigen::Vector3d demo_goal_;
  double demo_duration_ = 1.0;
  DmpWeights weights_;
};

/// Finite-difference derivative of samples over possibly non-uniform times: central inside,
/// one-sided at both ends. Used by both DMP fits.
[[nodiscard]] std::vector<Eigen::Vector3d> differentiate(std::span<const double> times,
                                                         std::span<const Eigen::Vector3d> values);

/// Locally weighted regression of targets f(t) against activations; one weight per basis and axis.
[[nodiscard]] DmpWeights regress_forcing(const PhaseBasis& basis, const DmpConfig& config,
                                         std::span<const double> phases, std::span<const Eigen::Vector3d> targets);

/// Validates demonstration times for the fits. @throws std::invalid_argument naming the sample.
void check_times(std::span<const double> times, std::size_t value_count, std::size_t min_samples, const char* who);

}  // namespace octamp::motion
