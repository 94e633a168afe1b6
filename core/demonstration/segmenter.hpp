#pragma once
// Automatic segmentation of a demonstration (paper Sec. II-B, III-B): a new segment starts when
// the end effector enters or leaves the surveillance sphere around the target object, or at each
// gripper open/close command. Only the target object is monitored, so passing near other objects
// creates no segment. Inside/outside uses hysteresis around the radius, so sensor noise at the
// border cannot produce a burst of tiny segments. A command at the very first sample closes no
// segment: no motion precedes it.

#include <vector>

#include "core/demonstration/demonstration_record.hpp"

namespace octamp::demonstration {

/// Why a segment ends.
enum class SegmentBoundary { EnterArea, LeaveArea, GripperOpen, GripperClose, EndOfDemonstration };

[[nodiscard]] const char* to_string(SegmentBoundary b);

/// Segmentation parameters, metres.
struct SegmenterConfig {
  double radius = 0.2;       ///< surveillance sphere around the target's origin
  double hysteresis = 0.01;  ///< enter below radius − h, leave above radius + h
};

/// One segment: samples [first, last] of the record (neighbours share their boundary sample,
/// so the motions chain without a gap), with the end-effector poses in the target's frame.
struct Segment {
  std::size_t first = 0;
  std::size_t last = 0;
  SegmentBoundary end = SegmentBoundary::EndOfDemonstration;
  GripperCommand gripper_at_end = GripperCommand::None;  ///< the command that closes the segment
  bool inside_area = false;      ///< state of the robot w.r.t. the sphere during the segment
  Pose world_T_target;           ///< target pose at the segment's first sample: its frame
  std::vector<double> times;     ///< from 0 at the segment's first sample
  std::vector<Pose> poses;       ///< end effector in the target frame
};

/// Splits demonstrations; stateless apart from its configuration.
class Segmenter {
 public:
  /// @throws std::invalid_argument if radius <= 0 or the hysteresis is negative or >= radius.
  explicit Segmenter(SegmenterConfig config = {});

  /// @throws std::invalid_argument if the record is invalid (see DemonstrationRecord::validate).
  [[nodiscard]] std::vector<Segment> segment(const DemonstrationRecord& record) const;

  [[nodiscard]] const SegmenterConfig& config() const { return config_; }

 private:
  SegmenterConfig config_;
};

}  // namespace octamp::demonstration
