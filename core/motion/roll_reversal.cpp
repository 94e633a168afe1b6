#include "core/motion/roll_reversal.hpp"

#include <cmath>
#include <numbers>
#include <vector>

namespace octamp::motion {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

Eigen::Quaterniond roll_about_z(double angle) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
}

// Each sample's roll relative to the first, unwrapped along the samples. The roll is the twist
// of the relative rotation about the tool's z (swing-twist: relative = swing * twist), whose
// angle is 2 atan2(z, w); a sample whose twist is undefined (the tool axis swung by a half
// turn, w = z = 0) keeps the previous sample's roll.
std::vector<double> rolls(const Trajectory& path) {
  std::vector<double> out;
  out.reserve(path.size());
  if (path.empty()) return out;
  const Eigen::Quaterniond start_inv = path.front().pose.orientation.conjugate();
  double previous = 0.0;
  for (const auto& point : path) {
    const Eigen::Quaterniond relative = start_inv * point.pose.orientation;
    double angle = previous;
    if (std::hypot(relative.w(), relative.z()) > 1e-9) {
      const double raw = 2.0 * std::atan2(relative.z(), relative.w());
      angle = raw + kTwoPi * std::round((previous - raw) / kTwoPi);
    }
    out.push_back(angle);
    previous = angle;
  }
  return out;
}

}  // namespace

double total_roll(const Trajectory& path) {
  const std::vector<double> r = rolls(path);
  return r.empty() ? 0.0 : r.back();
}

Trajectory roll_the_other_way(const Trajectory& path, double min_roll) {
  const std::vector<double> r = rolls(path);
  if (r.empty() || std::abs(r.back()) < min_roll) return path;
  const double end = r.back();
  const double scale = (end - std::copysign(kTwoPi, end)) / end;
  const Eigen::Quaterniond start = path.front().pose.orientation;
  const Eigen::Quaterniond start_inv = start.conjugate();
  Trajectory out = path;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Eigen::Quaterniond relative = start_inv * path[i].pose.orientation;
    const Eigen::Quaterniond swing = relative * roll_about_z(r[i]).conjugate();
    out[i].pose.orientation = (start * swing * roll_about_z(scale * r[i])).normalized();
  }
  return out;
}

}  // namespace octamp::motion
