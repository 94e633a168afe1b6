#include "core/motion/dmp.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>

#include "core/motion/lds.hpp"
#include "core/motion/local_quadratic_fit.hpp"

namespace octamp::motion {

namespace {

// Activations below e^-30 change no result and are skipped, which saves most exp() calls.
constexpr double kCutoff = 30.0;

}  // namespace

PhaseBasis::PhaseBasis(const DmpConfig& config) : alpha_x_(config.alpha_x) {
  const int n = config.basis_count;
  if (n < 2 || n > kMaxDmpBasis)
    throw std::invalid_argument("DMP basis count must be in [2, " + std::to_string(kMaxDmpBasis) + "], got " +
                                std::to_string(n));
  if (!(config.alpha_x > 0.0)) throw std::invalid_argument("DMP alpha_x must be positive");
  centers_.resize(n);
  widths_.resize(n);
  // centres evenly spaced in time, hence exponentially in phase
  for (int i = 0; i < n; ++i) centers_[i] = std::exp(-config.alpha_x * static_cast<double>(i) / (n - 1));
  for (int i = 0; i < n; ++i) {
    const double gap = i + 1 < n ? centers_[i] - centers_[i + 1] : centers_[i - 1] - centers_[i];
    // neighbours cross at e^-0.5 halfway between centres: smooth, yet local enough that the
    // per-basis regression has little bias
    widths_[i] = 2.0 / (gap * gap);
  }
}

double PhaseBasis::phase(double t, double tau) const { return std::exp(-alpha_x_ * t / tau); }

void PhaseBasis::gaussians(double x, DmpActivations& out) const {
  const int n = size();
  out.resize(n);
  for (int i = 0; i < n; ++i) {
    const double d = x - centers_[i];
    const double e = widths_[i] * d * d;
    out[i] = e < kCutoff ? std::exp(-e) : 0.0;
  }
}

void PhaseBasis::activations(double x, DmpActivations& out) const {
  gaussians(x, out);
  const double sum = out.sum();
  // far past the last centre every ψ underflows; the forcing is then x·(…) ≈ 0 anyway
  if (sum < 1e-300) {
    out.setZero();
    return;
  }
  out *= x / sum;
}

void check_times(std::span<const double> times, std::size_t value_count, std::size_t min_samples, const char* who) {
  if (times.size() != value_count)
    throw std::invalid_argument(std::string(who) + ": " + std::to_string(times.size()) + " times for " +
                                std::to_string(value_count) + " samples");
  if (times.size() < min_samples)
    throw std::invalid_argument(std::string(who) + ": needs at least " + std::to_string(min_samples) + " samples, got " +
                                std::to_string(times.size()));
  for (std::size_t i = 1; i < times.size(); ++i)
    if (!(times[i] > times[i - 1]))
      throw std::invalid_argument(std::string(who) + ": sample times must increase (sample " + std::to_string(i) + ")");
}

std::vector<Eigen::Vector3d> differentiate(std::span<const double> times, std::span<const Eigen::Vector3d> values) {
  const std::size_t n = values.size();
  std::vector<Eigen::Vector3d> d(n, Eigen::Vector3d::Zero());
  if (n < 2) return d;
  d[0] = (values[1] - values[0]) / (times[1] - times[0]);
  d[n - 1] = (values[n - 1] - values[n - 2]) / (times[n - 1] - times[n - 2]);
  for (std::size_t i = 1; i + 1 < n; ++i) d[i] = (values[i + 1] - values[i - 1]) / (times[i + 1] - times[i - 1]);
  return d;
}

Kinematics estimate_kinematics(std::span<const double> times, std::span<const Eigen::Vector3d> values,
                               const DerivativeOptions& options) {
  const std::size_t n = values.size();
  Kinematics k;
  k.value.assign(values.begin(), values.end());
  k.velocity = differentiate(times, values);
  k.acceleration = differentiate(times, k.velocity);
  const double sigma = options.smoothing_sigma;
  if (!(sigma > 0.0)) return k;
  LocalQuadraticFit fit(times, sigma);
  for (std::size_t i = 0; i < n; ++i) {
    const auto coeffs = fit.at(i, [&](std::size_t j) -> const Eigen::Vector3d& { return values[j]; });
    if (!coeffs) continue;
    // y(t_i + τ) ≈ a + b τ + c τ²: value a, velocity b, acceleration 2c
    k.value[i] = coeffs->row(0).transpose();
    k.velocity[i] = coeffs->row(1).transpose();
    k.acceleration[i] = 2.0 * coeffs->row(2).transpose();
  }
  return k;
}

DmpWeights regress_forcing(const PhaseBasis& basis, const DmpConfig& config, std::span<const double> phases,
                           std::span<const Eigen::Vector3d> targets) {
  const int n = basis.size();
  Eigen::ArrayXd denominator = Eigen::ArrayXd::Constant(n, config.regularization);
  Eigen::Matrix3Xd numerator = Eigen::Matrix3Xd::Zero(3, n);
  DmpActivations psi;
  for (std::size_t k = 0; k < phases.size(); ++k) {
    // per basis i: minimise Σ_k ψ_i(x_k) (f_k − w_i x_k)², the regression of Ijspeert et al.
    const double x = phases[k];
    basis.gaussians(x, psi);
    for (int i = 0; i < n; ++i) {
      if (psi[i] == 0.0) continue;
      numerator.col(i) += psi[i] * x * targets[k];
      denominator[i] += psi[i] * x * x;
    }
  }
  DmpWeights w(3, n);
  for (int i = 0; i < n; ++i) w.col(i) = numerator.col(i) / denominator[i];
  return w;
}

Dmp::Dmp(DmpConfig config, Eigen::Vector3d demo_start, Eigen::Vector3d demo_goal, double demo_duration,
         DmpWeights weights)
    : config_(config),
      basis_(config_),
      demo_start_(std::move(demo_start)),
      demo_goal_(std::move(demo_goal)),
      demo_duration_(demo_duration),
      weights_(std::move(weights)) {
  if (!(demo_duration_ > 0.0)) throw std::invalid_argument("Dmp: demonstrated duration must be positive");
  if (weights_.cols() != basis_.size())
    throw std::invalid_argument("Dmp: " + std::to_string(weights_.cols()) + " weight columns for " +
                                std::to_string(basis_.size()) + " basis functions");
}

Dmp Dmp::fit(std::span<const double> times, std::span<const Eigen::Vector3d> positions, const DmpConfig& config,
             const DerivativeOptions& derivatives) {
  check_times(times, positions.size(), 3, "Dmp::fit");
  const PhaseBasis basis(config);
  const double t0 = times.front();
  const double tau = times.back() - t0;
  const Kinematics kin = estimate_kinematics(times, positions, derivatives);
  const Eigen::Vector3d& goal = kin.value.back();
  std::vector<double> phases(times.size());
  std::vector<Eigen::Vector3d> targets(times.size());
  for (std::size_t k = 0; k < times.size(); ++k) {
    phases[k] = basis.phase(times[k] - t0, tau);
    // invert the transformation system for the forcing the demonstration needed
    targets[k] = tau * tau * kin.acceleration[k] -
                 config.alpha_z * (config.beta_z * (goal - kin.value[k]) - tau * kin.velocity[k]);
  }
  return Dmp(config, kin.value.front(), goal, tau, regress_forcing(basis, config, phases, targets));
}

Eigen::Vector3d Dmp::amplitude_scale(const Eigen::Vector3d& start, const Eigen::Vector3d& goal) const {
  const Eigen::Vector3d demo = demo_goal_ - demo_start_;
  const Eigen::Vector3d now = goal - start;
  Eigen::Vector3d k = Eigen::Vector3d::Ones();
  for (int d = 0; d < 3; ++d)
    if (std::abs(demo[d]) >= config_.amplitude_epsilon) k[d] = now[d] / demo[d];
  return k;
}

void Dmp::step(DmpState& s, const Eigen::Vector3d& goal, const Eigen::Vector3d& scale, const DmpActivations& a,
               double tau, double dt) const {
  const Eigen::Vector3d zdot = (config_.alpha_z * (config_.beta_z * (goal - s.y) - s.z) + forcing(a, scale)) / tau;
  s.z += zdot * dt;
  s.y += s.z * (dt / tau);
  s.time += dt;
}

std::vector<Eigen::Vector3d> Dmp::rollout(const Eigen::Vector3d& start, const Eigen::Vector3d& goal, double tau,
                                          double dt, double duration) const {
  if (!(tau > 0.0)) throw std::invalid_argument("Dmp::rollout: tau must be positive");
  const std::size_t n = sample_count(dt, duration);
  std::vector<Eigen::Vector3d> out;
  out.reserve(n);
  const Eigen::Vector3d scale = amplitude_scale(start, goal);
  DmpState s;
  s.y = start;
  out.push_back(s.y);
  DmpActivations a;
  for (std::size_t i = 1; i < n; ++i) {
    const double t_next = std::min(duration, static_cast<double>(i) * dt);
    const double h = t_next - s.time;
    basis_.activations(basis_.phase(s.time, tau), a);
    step(s, goal, scale, a, tau, h);
    s.time = t_next;
    out.push_back(s.y);
  }
  return out;
}

}  // namespace octamp::motion
