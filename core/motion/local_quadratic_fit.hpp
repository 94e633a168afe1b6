#pragma once
// Derivatives of sampled motion by a local quadratic fit: around each sample, a Gaussian-
// weighted least-squares fit y(t_i + tau) ~ a + b tau + c tau^2 over the samples within 3 sigma.
// Shared by the position and the orientation DMP fits, which differ only in what y is.

#include <cmath>
#include <cstddef>
#include <optional>
#include <span>

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace octamp::motion {

/// Fits the 3-vectors `sample(j)` around sample `i` of `times` (sorted) with weights
/// exp(-tau^2 / 2 sigma^2). Returns the coefficients as rows a, b, c (value, velocity and half
/// the acceleration at t_i), or nullopt when fewer than three samples lie within the window or
/// the fit is ill-conditioned. `window` is the running [lo, hi) of samples within reach of t_i;
/// calls must come in increasing i so it only ever moves forwards.
class LocalQuadraticFit {
 public:
  LocalQuadraticFit(std::span<const double> times, double sigma)
      // a hair wider than 3 sigma so that samples exactly at +-3 sigma fall in on both sides
      // alike; an asymmetric window would bias the acceleration of odd-order terms
      : times_(times), sigma_(sigma), reach_(3.0 * sigma * (1.0 + 1e-9)) {}

  template <class Sample>
  [[nodiscard]] std::optional<Eigen::Matrix3d> at(std::size_t i, Sample&& sample) {
    const std::size_t n = times_.size();
    while (times_[lo_] < times_[i] - reach_) ++lo_;
    while (hi_ < n && times_[hi_] <= times_[i] + reach_) ++hi_;
    if (hi_ - lo_ < 3) return std::nullopt;
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    Eigen::Matrix3d rhs = Eigen::Matrix3d::Zero();  // column m = sum of w tau^m y
    for (std::size_t j = lo_; j < hi_; ++j) {
      const double tau = times_[j] - times_[i];
      const double w = std::exp(-0.5 * tau * tau / (sigma_ * sigma_));
      const Eigen::Vector3d basis(1.0, tau, tau * tau);
      normal += w * basis * basis.transpose();
      rhs += w * sample(j) * basis.transpose();
    }
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(normal);
    if (ldlt.info() != Eigen::Success || ldlt.rcond() < 1e-12) return std::nullopt;
    return Eigen::Matrix3d(ldlt.solve(rhs.transpose()));  // rows a, b, c
  }

 private:
  std::span<const double> times_;
  double sigma_;
  double reach_;
  std::size_t lo_ = 0;
  std::size_t hi_ = 0;
};

}  // namespace octamp::motion
