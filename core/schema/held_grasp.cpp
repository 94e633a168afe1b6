#include "core/schema/held_grasp.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace octamp::schema {

namespace {

bool same(const Pose& a, const Pose& b) {
  return a.position == b.position && a.orientation.coeffs() == b.orientation.coeffs();
}

}  // namespace

bool operator==(const HeldGrasp& a, const HeldGrasp& b) {
  return same(a.hand_T_object, b.hand_T_object) && same(a.target_T_object, b.target_T_object);
}

namespace {

// Yaw of the tool's approach axis (its z) about the frame's vertical, or nullopt when the
// approach is within 60 degrees of vertical (a grasp from above has no side it came from).
std::optional<double> approach_yaw(const Pose& frame_T_hand) {
  const Eigen::Vector3d a = frame_T_hand.orientation * Eigen::Vector3d::UnitZ();
  if (a.head<2>().norm() < 0.5) return std::nullopt;
  return std::atan2(a.y(), a.x());
}

}  // namespace

GraspCorrection grasp_correction(const HeldGrasp& demonstrated, const Pose& hand_T_object_now,
                                 const Pose& target_T_object_now, double yaw_symmetry, GraspMapping mapping) {
  GraspCorrection out;
  if (mapping == GraspMapping::Hand) return out;
  if (mapping == GraspMapping::TurnedObject) {
    const auto demo_yaw = approach_yaw(demonstrated.target_T_object * demonstrated.hand_T_object.inverse());
    const auto now_yaw = approach_yaw(target_T_object_now * hand_T_object_now.inverse());
    if (demo_yaw && now_yaw)
      out.turn.orientation = Eigen::Quaterniond(
          Eigen::AngleAxisd(std::remainder(*now_yaw - *demo_yaw, 2.0 * std::numbers::pi), Eigen::Vector3d::UnitZ()));
  }
  // the turn about the object's own z that takes its (turned) demonstrated orientation to the
  // present one (the twist part of the relative rotation), rounded to a turn the shape cannot
  // tell from no turn at all
  const Eigen::Quaterniond relative =
      (out.turn.orientation * demonstrated.target_T_object.orientation).conjugate() * target_T_object_now.orientation;
  double twist = 2.0 * std::atan2(relative.z(), relative.w());
  twist = yaw_symmetry > 0.0 ? yaw_symmetry * std::round(twist / yaw_symmetry) : 0.0;
  Pose symmetry;
  symmetry.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(twist, Eigen::Vector3d::UnitZ()));
  // trajectory * D * hand_T_object_now = trajectory * hand_T_object_demonstrated * symmetry:
  // the object where the demonstration had it, up to its symmetry
  out.grasp = demonstrated.hand_T_object * symmetry * hand_T_object_now.inverse();
  return out;
}

namespace {

void put(std::string& out, const Pose& p) {
  const double v[7] = {p.position.x(),    p.position.y(),    p.position.z(),   p.orientation.w(),
                       p.orientation.x(), p.orientation.y(), p.orientation.z()};
  char buf[32];
  for (double x : v) {
    std::snprintf(buf, sizeof buf, "%.17g", x);
    if (!out.empty()) out += ' ';
    out += buf;
  }
}

Pose take(const std::vector<double>& v, std::size_t at, const char* which) {
  const Eigen::Quaterniond q(v[at + 3], v[at + 4], v[at + 5], v[at + 6]);
  if (std::abs(q.norm() - 1.0) > 1e-6)
    throw std::invalid_argument(std::string("held grasp: the ") + which + " orientation is not a unit quaternion");
  // taken as written (no renormalising): a stored grasp reads back to the bit
  Pose p;
  p.position = Eigen::Vector3d(v[at], v[at + 1], v[at + 2]);
  p.orientation = q;
  return p;
}

}  // namespace

std::string serialize(const HeldGrasp& grasp) {
  std::string out;
  put(out, grasp.hand_T_object);
  put(out, grasp.target_T_object);
  return out;
}

HeldGrasp parse_held_grasp(std::string_view text) {
  std::istringstream in{std::string(text)};
  std::vector<double> v;
  std::string word;
  while (in >> word) {
    double x = 0.0;
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), x);
    if (ec != std::errc() || end != word.data() + word.size())
      throw std::invalid_argument("held grasp: '" + word + "' is not a number");
    if (!std::isfinite(x)) throw std::invalid_argument("held grasp: '" + word + "' is not finite");
    v.push_back(x);
  }
  if (v.size() != 14)
    throw std::invalid_argument("held grasp: expected 14 numbers (two poses), found " + std::to_string(v.size()));
  return HeldGrasp{take(v, 0, "hand"), take(v, 7, "target")};
}

}  // namespace octamp::schema
