// Segmentation of synthetic demonstrations: sphere entry/exit, gripper events, hysteresis at
// the border, only the target monitored, segments expressed in the target frame.
#include <gtest/gtest.h>

#include <random>

#include "core/demonstration/segmenter.hpp"

namespace octamp::demonstration {
namespace {

constexpr double kRate = 500.0;

// A pick: approach from 0.5 m along x, close the gripper 5 cm from the target, lift 0.4 m.
DemonstrationRecord make_pick(const Pose& target) {
  DemonstrationRecord r;
  r.target_object = "bottle";
  r.source = "synthetic";
  double t = 0.0;
  const auto add = [&](const Eigen::Vector3d& offset, GripperCommand g = GripperCommand::None) {
    DemonstrationSample s;
    s.time = t;
    t += 1.0 / kRate;
    s.target = target;
    s.end_effector = Pose::from(target.position + offset, Eigen::Quaterniond::Identity());
    s.gripper = g;
    r.samples.push_back(s);
  };
  for (int i = 0; i <= 500; ++i) add({0.5 - 0.45 * i / 500.0, 0.0, 0.0});
  add({0.05, 0.0, 0.0}, GripperCommand::Close);
  for (int i = 1; i <= 500; ++i) add({0.05, 0.0, 0.4 * i / 500.0});
  return r;
}

TEST(Segmenter, SplitsAtSphereEntryGripperAndExit) {
  const Pose target = Pose::from({0.6, 0.2, 0.8}, Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ())));
  const auto segments = Segmenter().segment(make_pick(target));
  ASSERT_EQ(segments.size(), 4u);
  EXPECT_EQ(segments[0].end, SegmentBoundary::EnterArea);
  EXPECT_FALSE(segments[0].inside_area);
  EXPECT_EQ(segments[1].end, SegmentBoundary::GripperClose);
  EXPECT_EQ(segments[1].gripper_at_end, GripperCommand::Close);
  EXPECT_TRUE(segments[1].inside_area);
  EXPECT_EQ(segments[2].end, SegmentBoundary::LeaveArea);
  EXPECT_TRUE(segments[2].inside_area);
  EXPECT_EQ(segments[3].end, SegmentBoundary::EndOfDemonstration);
  EXPECT_FALSE(segments[3].inside_area);
  // entry happens once the distance drops below radius − hysteresis = 0.19 m
  const auto& entry = segments[0];
  const double d = (entry.poses.back().position).norm();
  EXPECT_LT(d, 0.19);
  EXPECT_GT(d, 0.19 - 0.45 / 500.0 - 1e-12);
}

TEST(Segmenter, SegmentsChainAndAreInTheTargetFrame) {
  const Pose target = Pose::from({0.6, 0.2, 0.8}, Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ())));
  const DemonstrationRecord record = make_pick(target);
  const auto segments = Segmenter().segment(record);
  ASSERT_FALSE(segments.empty());
  EXPECT_EQ(segments.front().first, 0u);
  EXPECT_EQ(segments.back().last, record.samples.size() - 1);
  for (std::size_t k = 0; k + 1 < segments.size(); ++k) EXPECT_EQ(segments[k].last, segments[k + 1].first);
  for (const auto& seg : segments) {
    ASSERT_EQ(seg.poses.size(), seg.last - seg.first + 1);
    EXPECT_DOUBLE_EQ(seg.times.front(), 0.0);
    for (std::size_t i = 0; i < seg.poses.size(); ++i) {
      const Pose world = target * seg.poses[i];
      EXPECT_LT((world.position - record.samples[seg.first + i].end_effector.position).norm(), 1e-12);
    }
  }
  // frame changes keep distances: the approach still starts 0.5 m from the target
  const Eigen::Vector3d local_start = segments[0].poses.front().position;
  EXPECT_NEAR(local_start.norm(), 0.5, 1e-12);
}

TEST(Segmenter, NoiseAtTheBorderDoesNotChatter) {
  // hover at 0.2 m with ±6 mm noise for 2 s, then go in: exactly one entry
  DemonstrationRecord r;
  r.target_object = "cup";
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> noise(-0.006, 0.006);
  double t = 0.0;
  const auto add = [&](double distance) {
    DemonstrationSample s;
    s.time = t;
    t += 1.0 / kRate;
    s.end_effector.position = Eigen::Vector3d(distance, 0.0, 0.0);
    r.samples.push_back(s);
  };
  for (int i = 0; i < 1000; ++i) add(0.2 + noise(rng));
  for (int i = 0; i < 200; ++i) add(0.2 - 0.15 * i / 200.0 + noise(rng));
  const auto with_hysteresis = Segmenter().segment(r);
  EXPECT_LE(with_hysteresis.size(), 2u);
  // the same record without hysteresis chatters: the test would catch a missing band
  const auto without = Segmenter(SegmenterConfig{0.2, 0.0}).segment(r);
  EXPECT_GT(without.size(), 20u);
}

TEST(Segmenter, OnlyTheTargetIsMonitored) {
  DemonstrationRecord r = make_pick(Pose::from({0.6, 0.2, 0.8}, Eigen::Quaterniond::Identity()));
  // another object the hand sweeps right through
  ObjectTrack other{"cup", {}};
  for (const auto& s : r.samples) other.poses.push_back(Pose::from(s.end_effector.position + Eigen::Vector3d(0, 0.01, 0), Eigen::Quaterniond::Identity()));
  r.others.push_back(other);
  EXPECT_EQ(Segmenter().segment(r).size(), 4u);
}

TEST(Segmenter, GripperOpenAndCloseEachStartASegment) {
  DemonstrationRecord r = make_pick(Pose::identity());
  // a release and re-grasp far outside the sphere, during the lift
  r.samples[900].gripper = GripperCommand::Open;
  r.samples[950].gripper = GripperCommand::Close;
  const auto segments = Segmenter().segment(r);
  ASSERT_EQ(segments.size(), 6u);
  EXPECT_EQ(segments[3].end, SegmentBoundary::GripperOpen);
  EXPECT_EQ(segments[3].last, 900u);
  EXPECT_EQ(segments[4].end, SegmentBoundary::GripperClose);
  EXPECT_EQ(segments[4].gripper_at_end, GripperCommand::Close);
}

TEST(Segmenter, RadiusIsAParameter) {
  // with a 0.3 m sphere the entry happens earlier in the approach
  const DemonstrationRecord r = make_pick(Pose::identity());
  const auto small = Segmenter().segment(r);
  const auto large = Segmenter(SegmenterConfig{0.3, 0.01}).segment(r);
  ASSERT_EQ(large.size(), 4u);
  EXPECT_LT(large[0].last, small[0].last);
  EXPECT_LT(large[0].poses.back().position.norm(), 0.29);
}

TEST(Segmenter, RejectsInvalidRecordsAndConfigs) {
  DemonstrationRecord r = make_pick(Pose::identity());
  r.samples[10].time = r.samples[9].time;
  EXPECT_THROW((void)Segmenter().segment(r), std::invalid_argument);
  DemonstrationRecord short_record;
  short_record.samples.resize(1);
  EXPECT_THROW((void)Segmenter().segment(short_record), std::invalid_argument);
  DemonstrationRecord bad_track = make_pick(Pose::identity());
  bad_track.others.push_back({"cup", {Pose::identity()}});
  EXPECT_THROW((void)Segmenter().segment(bad_track), std::invalid_argument);
  EXPECT_THROW((void)Segmenter(SegmenterConfig{0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW((void)Segmenter(SegmenterConfig{0.2, 0.25}), std::invalid_argument);
}

}  // namespace
}  // namespace octamp::demonstration
