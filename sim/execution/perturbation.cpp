#include "sim/execution/perturbation.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace octamp::sim {

namespace {

double number(const std::string& s, const std::string& what, const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != s.size() || !std::isfinite(v))
    throw std::invalid_argument("perturbation '" + text + "': " + what + " '" + s + "' is not a number");
  return v;
}

}  // namespace

Perturbation parse_perturbation(const std::string& text) {
  Perturbation p;
  const auto at = text.find('@');
  if (at == std::string::npos) throw std::invalid_argument("perturbation '" + text + "': missing '@TRIGGER' (t=S or near=D)");
  const std::string head = text.substr(0, at);
  const std::string trigger = text.substr(at + 1);
  std::vector<std::string> parts;
  std::stringstream ss(head);
  for (std::string s; std::getline(ss, s, ':');) parts.push_back(s);
  if (parts.size() < 2 || parts.size() > 3 || parts[0].empty())
    throw std::invalid_argument("perturbation '" + text + "': expected OBJECT:FX,FY,FZ[:DURATION]@TRIGGER");
  p.object = parts[0];
  std::vector<std::string> f;
  std::stringstream fs(parts[1]);
  for (std::string s; std::getline(fs, s, ',');) f.push_back(s);
  if (f.size() != 3) throw std::invalid_argument("perturbation '" + text + "': the force needs three components FX,FY,FZ");
  for (int i = 0; i < 3; ++i) p.force[i] = number(f[static_cast<std::size_t>(i)], "force component", text);
  if (parts.size() == 3) p.duration = number(parts[2], "duration", text);
  if (!(p.duration > 0.0) || p.duration > 5.0)
    throw std::invalid_argument("perturbation '" + text + "': the duration must be in (0, 5] s");
  if (trigger.rfind("t=", 0) == 0) {
    p.at_time = number(trigger.substr(2), "time", text);
    if (*p.at_time < 0.0) throw std::invalid_argument("perturbation '" + text + "': the time must be >= 0");
  } else if (trigger.rfind("near=", 0) == 0) {
    p.near = number(trigger.substr(5), "distance", text);
    if (!(*p.near > 0.0)) throw std::invalid_argument("perturbation '" + text + "': the distance must be > 0");
  } else {
    throw std::invalid_argument("perturbation '" + text + "': unknown trigger '" + trigger + "' (t=S or near=D)");
  }
  return p;
}

PerturbationSchedule::PerturbationSchedule(std::vector<Perturbation> pushes, std::vector<int> bodies, double start_time)
    : pushes_(std::move(pushes)), bodies_(std::move(bodies)), started_(pushes_.size(), -1.0),
      done_(pushes_.size(), false), start_position_(pushes_.size()), moved_(pushes_.size(), -1.0),
      start_time_(start_time) {}

void PerturbationSchedule::update(World& world, const Eigen::Vector3d& tcp) {
  mjData* d = world.rawMutable();
  for (std::size_t i = 0; i < pushes_.size(); ++i) {
    if (done_[i]) {
      if (moved_[i] < 0.0 && world.time() - started_[i] >= pushes_[i].duration + 0.5) {
        moved_[i] = (world.bodyPose(bodies_[i]).position - start_position_[i]).head<2>().norm();
        char b[120];
        std::snprintf(b, sizeof b, "t=%.3f s: %s moved %.1f mm", world.time(), pushes_[i].object.c_str(), moved_[i] * 1000.0);
        fired_.emplace_back(b);
      }
      continue;
    }
    const Perturbation& p = pushes_[i];
    double* xfrc = d->xfrc_applied + 6 * bodies_[i];
    if (started_[i] < 0.0) {
      const Eigen::Vector3d at = world.bodyPose(bodies_[i]).position;
      const bool fire = (p.at_time && world.time() - start_time_ >= *p.at_time) || (p.near && (tcp - at).norm() <= *p.near);
      if (!fire) continue;
      started_[i] = world.time();
      start_position_[i] = at;
      for (int k = 0; k < 3; ++k) xfrc[k] = p.force[k];
      char b[160];
      std::snprintf(b, sizeof b, "t=%.3f s: pushed %s by (%g, %g, %g) N for %g s", world.time(), p.object.c_str(),
                    p.force.x(), p.force.y(), p.force.z(), p.duration);
      fired_.emplace_back(b);
    } else if (world.time() - started_[i] >= p.duration) {
      for (int k = 0; k < 6; ++k) xfrc[k] = 0.0;
      done_[i] = true;
    }
  }
}

}  // namespace octamp::sim
