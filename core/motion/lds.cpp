#include "core/motion/lds.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace octamp::motion {

namespace {

void require_positive(double v, const char* what) {
  if (!(v > 0.0)) throw std::invalid_argument(std::string("Lds: ") + what + " must be positive, got " + std::to_string(v));
}

}  // namespace

std::size_t sample_count(double dt, double duration) {
  if (!(dt > 0.0)) throw std::invalid_argument("trajectory time step must be positive, got " + std::to_string(dt));
  if (!(duration >= 0.0) || !std::isfinite(duration))
    throw std::invalid_argument("trajectory duration must be finite and non-negative, got " + std::to_string(duration));
  // Round so 3 s at 2 ms gives 1501 samples despite floating-point division.
  return static_cast<std::size_t>(std::llround(std::ceil(duration / dt - 1e-9))) + 1;
}

Lds::Lds(LdsParameters parameters) : parameters_(std::move(parameters)) {
  require_positive(parameters_.gain, "gain");
  require_positive(parameters_.angular_gain, "angular gain");
  require_positive(parameters_.max_speed, "max speed");
  require_positive(parameters_.max_angular_speed, "max angular speed");
  require_positive(parameters_.duration, "duration");
  parameters_.goal.orientation.normalize();
}

Lds Lds::fit(std::span<const double> times, std::span<const Pose> poses, const LdsFitOptions& options) {
  if (times.size() != poses.size() || times.size() < 2)
    throw std::invalid_argument("Lds::fit needs at least two samples with one time each");
  double peak_speed = 0.0;
  double peak_angular = 0.0;
  for (std::size_t i = 1; i < times.size(); ++i) {
    const double dt = times[i] - times[i - 1];
    if (!(dt > 0.0)) throw std::invalid_argument("Lds::fit: sample times must increase (sample " + std::to_string(i) + ")");
    peak_speed = std::max(peak_speed, (poses[i].position - poses[i - 1].position).norm() / dt);
    peak_angular = std::max(peak_angular, geometry::angle_between(poses[i - 1].orientation, poses[i].orientation) / dt);
  }
  LdsParameters p;
  p.goal = poses.back();
  p.duration = times.back() - times.front();
  // Exponential decay e^{-kT} = residual gives k; the same rate for both parts keeps them in step.
  p.gain = -std::log(options.residual_at_duration) / p.duration;
  p.angular_gain = p.gain;
  p.max_speed = std::max(options.min_speed, options.speed_margin * peak_speed);
  p.max_angular_speed = std::max(options.min_angular_speed, options.speed_margin * peak_angular);
  return Lds(p);
}

Pose Lds::step(const Pose& current, double dt) const {
  const auto& p = parameters_;
  Pose next;
  // position: exact solution of ẋ = −k e over dt, then clamp the step length to the speed cap;
  // a clamped step still moves straight toward the goal, so the error keeps shrinking
  const Eigen::Vector3d error = current.position - p.goal.position;
  Eigen::Vector3d delta = error * (std::exp(-p.gain * dt) - 1.0);
  const double limit = p.max_speed * dt;
  const double len = delta.norm();
  if (len > limit) delta *= limit / len;
  next.position = current.position + delta;

  // orientation: the same decay applied to the rotation vector of current·goal⁻¹
  const Eigen::Vector3d r = geometry::rotation_vector(current.orientation * p.goal.orientation.conjugate());
  const double angle = r.norm();
  double new_angle = angle * std::exp(-p.angular_gain * dt);
  new_angle = std::max(new_angle, angle - p.max_angular_speed * dt);
  const Eigen::Vector3d r_next = angle > 0.0 ? Eigen::Vector3d(r * (new_angle / angle)) : Eigen::Vector3d::Zero();
  next.orientation = (geometry::quaternion_from_rotation_vector(r_next) * p.goal.orientation).normalized();
  return next;
}

Trajectory Lds::rollout(const Pose& start, double dt, double duration) const {
  const std::size_t n = sample_count(dt, duration);
  Trajectory out;
  out.reserve(n);
  Pose x = start;
  x.orientation.normalize();
  out.push_back({0.0, x});
  for (std::size_t i = 1; i < n; ++i) {
    const double t = std::min(duration, static_cast<double>(i) * dt);
    const double h = t - out.back().time;
    x = step(x, h);
    out.push_back({t, x});
  }
  return out;
}

}  // namespace octamp::motion
