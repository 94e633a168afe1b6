#include "core/demonstration/demonstration_record.hpp"

#include <cmath>
#include <stdexcept>

namespace octamp::demonstration {

namespace {

bool unit(const Eigen::Quaterniond& q) { return std::abs(q.norm() - 1.0) < 1e-6; }

}  // namespace

void DemonstrationRecord::validate() const {
  const auto fail = [&](const std::string& cause) {
    throw std::invalid_argument("demonstration of '" + target_object + "': " + cause);
  };
  if (samples.size() < 2) fail("needs at least two samples, has " + std::to_string(samples.size()));
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& s = samples[i];
    if (!std::isfinite(s.time)) fail("sample " + std::to_string(i) + " has a non-finite time");
    if (i > 0 && !(s.time > samples[i - 1].time)) fail("sample times must increase (sample " + std::to_string(i) + ")");
    if (!unit(s.end_effector.orientation) || !unit(s.target.orientation))
      fail("sample " + std::to_string(i) + " has a non-unit quaternion");
    if (!s.end_effector.position.allFinite() || !s.target.position.allFinite())
      fail("sample " + std::to_string(i) + " has a non-finite position");
  }
  for (const auto& track : others)
    if (track.poses.size() != samples.size())
      fail("track '" + track.name + "' has " + std::to_string(track.poses.size()) + " poses for " +
           std::to_string(samples.size()) + " samples");
  if (!held_object.empty() && track(held_object) == nullptr)
    fail("the held object '" + held_object + "' has no track");
}

const ObjectTrack* DemonstrationRecord::track(const std::string& name) const {
  for (const auto& t : others)
    if (t.name == name) return &t;
  return nullptr;
}

}  // namespace octamp::demonstration
