#include "core/motion/quaternion_dmp.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>

#include "core/geometry/pose.hpp"
#include "core/motion/lds.hpp"
#include "core/motion/local_quadratic_fit.hpp"

namespace octamp::motion {

using geometry::quaternion_from_rotation_vector;
using geometry::rotation_vector;

QuaternionDmp::QuaternionDmp(DmpConfig config, Eigen::Quaterniond demo_start, Eigen::Quaterniond demo_goal,
                             double demo_duration, DmpWeights weights)
    : config_(config),
      basis_(config_),
      demo_start_(demo_start.normalized()),
      demo_goal_(demo_goal.normalized()),
      demo_duration_(demo_duration),
      weights_(std::move(weights)) {
  if (!(demo_duration_ > 0.0)) throw std::invalid_argument("QuaternionDmp: demonstrated duration must be positive");
  if (weights_.cols() != basis_.size())
    throw std::invalid_argument("QuaternionDmp: " + std::to_string(weights_.cols()) + " weight columns for " +
                                std::to_string(basis_.size()) + " basis functions");
}

RotationKinematics estimate_rotation_kinematics(std::span<const double> times,
                                                std::span<const Eigen::Quaterniond> orientations,
                                                const DerivativeOptions& options) {
  const std::size_t n = orientations.size();
  RotationKinematics k;
  k.value.reserve(n);
  for (const auto& q : orientations) k.value.push_back(q.normalized());
  // finite differences first: the answer where the window is too small, or without smoothing
  k.velocity.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = i == 0 ? 0 : i - 1;
    const std::size_t hi = i + 1 == n ? i : i + 1;
    k.velocity[i] = rotation_vector(k.value[hi] * k.value[lo].conjugate()) / (times[hi] - times[lo]);
  }
  k.acceleration = differentiate(times, k.velocity);
  const double sigma = options.smoothing_sigma;
  if (!(sigma > 0.0)) return k;
  std::vector<Eigen::Quaterniond> smoothed = k.value;
  LocalQuadraticFit fit(times, sigma);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Quaterniond centre_inverse = k.value[i].conjugate();
    const auto coeffs =
        fit.at(i, [&](std::size_t j) { return rotation_vector(k.value[j] * centre_inverse); });
    if (!coeffs) continue;
    // r(τ) ≈ a + b τ + c τ² in the chart at q_i: at r = 0 the chart's derivatives are ω and α
    smoothed[i] = (quaternion_from_rotation_vector(coeffs->row(0).transpose()) * k.value[i]).normalized();
    k.velocity[i] = coeffs->row(1).transpose();
    k.acceleration[i] = 2.0 * coeffs->row(2).transpose();
  }
  k.value = std::move(smoothed);
  return k;
}

QuaternionDmp QuaternionDmp::fit(std::span<const double> times, std::span<const Eigen::Quaterniond> orientations,
                                 const DmpConfig& config, const DerivativeOptions& derivatives) {
  check_times(times, orientations.size(), 3, "QuaternionDmp::fit");
  const PhaseBasis basis(config);
  const std::size_t n = times.size();
  const double t0 = times.front();
  const double tau = times.back() - t0;
  const RotationKinematics kin = estimate_rotation_kinematics(times, orientations, derivatives);
  const Eigen::Quaterniond& goal = kin.value.back();

  std::vector<double> phases(n);
  std::vector<Eigen::Vector3d> targets(n);
  for (std::size_t k = 0; k < n; ++k) {
    phases[k] = basis.phase(times[k] - t0, tau);
    const Eigen::Vector3d error = rotation_vector(goal * kin.value[k].conjugate());
    targets[k] = tau * tau * kin.acceleration[k] - config.alpha_z * (config.beta_z * error - tau * kin.velocity[k]);
  }
  return QuaternionDmp(config, kin.value.front(), goal, tau, regress_forcing(basis, config, phases, targets));
}

void QuaternionDmp::step(QuaternionDmpState& s, const Eigen::Quaterniond& goal, const DmpActivations& a, double tau,
                         double dt) const {
  const Eigen::Vector3d error = rotation_vector(goal * s.q.conjugate());
  const Eigen::Vector3d zdot = (config_.alpha_z * (config_.beta_z * error - s.z) + weights_ * a) / tau;
  s.z += zdot * dt;
  // integrating on the group keeps |q| = 1 up to rounding; normalising removes that too
  s.q = (quaternion_from_rotation_vector(s.z * (dt / tau)) * s.q).normalized();
  s.time += dt;
}

std::vector<Eigen::Quaterniond> QuaternionDmp::rollout(const Eigen::Quaterniond& start, const Eigen::Quaterniond& goal,
                                                       double tau, double dt, double duration) const {
  if (!(tau > 0.0)) throw std::invalid_argument("QuaternionDmp::rollout: tau must be positive");
  const std::size_t n = sample_count(dt, duration);
  std::vector<Eigen::Quaterniond> out;
  out.reserve(n);
  QuaternionDmpState s;
  s.q = start.normalized();
  out.push_back(s.q);
  const Eigen::Quaterniond g = goal.normalized();
  DmpActivations a;
  for (std::size_t i = 1; i < n; ++i) {
    const double t_next = std::min(duration, static_cast<double>(i) * dt);
    basis_.activations(basis_.phase(s.time, tau), a);
    step(s, g, a, tau, t_next - s.time);
    s.time = t_next;
    out.push_back(s.q);
  }
  return out;
}

}  // namespace octamp::motion
