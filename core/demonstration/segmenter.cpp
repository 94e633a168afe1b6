#include "core/demonstration/segmenter.hpp"

#include <optional>
#include <stdexcept>
#include <string>

namespace octamp::demonstration {

const char* to_string(SegmentBoundary b) {
  switch (b) {
    case SegmentBoundary::EnterArea: return "enter-area";
    case SegmentBoundary::LeaveArea: return "leave-area";
    case SegmentBoundary::GripperOpen: return "gripper-open";
    case SegmentBoundary::GripperClose: return "gripper-close";
    case SegmentBoundary::EndOfDemonstration: break;
  }
  return "end";
}

Segmenter::Segmenter(SegmenterConfig config) : config_(config) {
  if (!(config_.radius > 0.0))
    throw std::invalid_argument("segmenter: radius must be positive, got " + std::to_string(config_.radius));
  if (!(config_.hysteresis >= 0.0) || config_.hysteresis >= config_.radius)
    throw std::invalid_argument("segmenter: hysteresis must be in [0, radius), got " + std::to_string(config_.hysteresis));
}

std::vector<Segment> Segmenter::segment(const DemonstrationRecord& record) const {
  record.validate();
  const auto& s = record.samples;
  const double enter = config_.radius - config_.hysteresis;
  const double leave = config_.radius + config_.hysteresis;

  // breaks: (sample index, reason); an index closes the segment that ends there
  struct Break {
    std::size_t at;
    SegmentBoundary why;
    GripperCommand gripper;
  };
  std::vector<Break> breaks;
  std::vector<bool> inside_at(s.size());
  bool inside = (s[0].end_effector.position - s[0].target.position).norm() < config_.radius;
  inside_at[0] = inside;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double d = (s[i].end_effector.position - s[i].target.position).norm();
    std::optional<SegmentBoundary> why;
    if (!inside && d < enter) {
      inside = true;
      why = SegmentBoundary::EnterArea;
    } else if (inside && d > leave) {
      inside = false;
      why = SegmentBoundary::LeaveArea;
    }
    inside_at[i] = inside;
    // a gripper command at the same sample as a crossing closes one segment, named by the command
    if (s[i].gripper != GripperCommand::None)
      why = s[i].gripper == GripperCommand::Open ? SegmentBoundary::GripperOpen : SegmentBoundary::GripperClose;
    if (why && i + 1 < s.size()) breaks.push_back({i, *why, s[i].gripper});
  }
  const GripperCommand last_command = s.back().gripper;
  breaks.push_back({s.size() - 1,
                    last_command == GripperCommand::Open    ? SegmentBoundary::GripperOpen
                    : last_command == GripperCommand::Close ? SegmentBoundary::GripperClose
                                                            : SegmentBoundary::EndOfDemonstration,
                    last_command});

  std::vector<Segment> out;
  out.reserve(breaks.size());
  std::size_t first = 0;
  for (const auto& b : breaks) {
    Segment seg;
    seg.first = first;
    seg.last = b.at;
    seg.end = b.why;
    seg.gripper_at_end = b.gripper;
    // a crossing at `first` already set the state that holds through this segment
    seg.inside_area = inside_at[first];
    seg.world_T_target = s[first].target;
    const double t0 = s[first].time;
    for (std::size_t i = first; i <= b.at; ++i) {
      seg.times.push_back(s[i].time - t0);
      seg.poses.push_back(geometry::express_in(seg.world_T_target, s[i].end_effector));
    }
    out.push_back(std::move(seg));
    first = b.at;
  }
  return out;
}

}  // namespace octamp::demonstration
