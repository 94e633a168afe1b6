// Primitive selection from the demonstration, the anti-overshoot reach, object-frame mapping,
// and the exact text round trip of parameters.
#include <gtest/gtest.h>

#include "core/motion/primitive.hpp"
#include "learning_fixtures.hpp"

namespace octamp::motion {
namespace {

constexpr double kDt = 0.002;

// How far a trajectory leaves the box spanned by its own start and the demonstrated path: a
// motion that only approaches and then does what was shown stays inside; an overshoot does not.
double overshoot(const Trajectory& traj, const std::vector<Pose>& demo) {
  Eigen::AlignedBox3d box(traj.front().pose.position);
  for (const auto& p : demo) box.extend(p.position);
  double worst = 0.0;
  for (const auto& p : traj) worst = std::max(worst, box.exteriorDistance(p.pose.position));
  return worst;
}

TEST(ClassifyMotion, StraightMotionIsLinearShapedMotionIsNot) {
  const Pose a = Pose::from({0.3, 0.1, 0.2}, Eigen::Quaterniond::Identity());
  const Pose b = Pose::from({0.0, 0.0, 0.05}, Eigen::Quaterniond(Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ())));
  EXPECT_EQ(classify_motion(testing::make_straight_demo(a, b, 1.5, 200.0).poses), PrimitiveKind::Linear);
  // curved path, no tilt
  EXPECT_EQ(classify_motion(testing::make_shaped_demo({0.2, 0, 0}, {0, 0, 0}, 2.0, 200.0, 0.05, 0.0).poses),
            PrimitiveKind::Shaped);
  // straight path, but a tilt out and back (a pour)
  EXPECT_EQ(classify_motion(testing::make_shaped_demo({0.2, 0, 0}, {0, 0, 0}, 2.0, 200.0, 0.0, 0.8).poses),
            PrimitiveKind::Shaped);
}

TEST(ClassifyMotion, BackAndForthOnTheChordIsShaped) {
  std::vector<Pose> poses;
  for (double x : {0.0, 0.05, 0.1, 0.05, 0.1, 0.2}) poses.push_back(Pose::from({x, 0, 0}, Eigen::Quaterniond::Identity()));
  EXPECT_EQ(classify_motion(poses), PrimitiveKind::Shaped);
}

TEST(MotionPrimitive, FitPicksTheFamilyFromTheData) {
  const Pose a = Pose::from({0.3, 0.1, 0.2}, Eigen::Quaterniond::Identity());
  const Pose b = Pose::from({0.0, 0.0, 0.05}, Eigen::Quaterniond::Identity());
  const auto straight = testing::make_straight_demo(a, b, 1.5, 500.0);
  const auto shaped = testing::make_shaped_demo({0.15, 0, 0.1}, {0, 0.05, 0.12}, 2.0, 500.0);
  EXPECT_EQ(MotionPrimitive::fit(straight.times, straight.poses).kind(), PrimitiveKind::Linear);
  EXPECT_EQ(MotionPrimitive::fit(shaped.times, shaped.poses).kind(), PrimitiveKind::Shaped);
}

TEST(MotionPrimitive, LinearReachRemovesOvershootOfPlainDmpOnFarStart) {
  // z moves 4 cm net but 7 cm out and back: a small amplitude the plain DMP rescales a lot
  const auto demo = testing::make_shaped_demo({0.15, 0.0, 0.1}, {0.0, 0.05, 0.14}, 2.0, 500.0, 0.05, 0.3);
  const MotionPrimitive fitted = MotionPrimitive::fit(demo.times, demo.poses);
  ASSERT_NE(fitted.shaped(), nullptr);
  ShapedPrimitive plain = *fitted.shaped();
  plain.reach_first = false;
  const MotionPrimitive plain_dmp(plain);

  // far start outside the surveillance sphere: every axis amplitude differs from the demonstration
  const Pose far = Pose::from({0.9, -0.6, 0.7}, demo.poses.front().orientation);
  const Eigen::Vector3d goal = fitted.goal().position;
  const Trajectory with_plain = plain_dmp.generate(far, kDt);
  const Trajectory with_reach = fitted.generate(far, kDt);

  const double plain_overshoot = overshoot(with_plain, demo.poses);
  const double reach_overshoot = overshoot(with_reach, demo.poses);
  EXPECT_GT(plain_overshoot, 0.05) << "the plain DMP should overshoot here, else the test shows nothing";
  EXPECT_LT(reach_overshoot, 2e-3);
  EXPECT_LT((with_reach.back().pose.position - goal).norm(), 1e-3);
  // after the reach the trajectory is the demonstrated shape
  const Trajectory from_start = fitted.generate(demo.poses.front(), kDt);
  const std::size_t offset = with_reach.size() - from_start.size();
  double worst = 0.0;
  for (std::size_t i = 0; i < from_start.size(); ++i)
    worst = std::max(worst, (with_reach[offset + i].pose.position - from_start[i].pose.position).norm());
  EXPECT_LT(worst, 5e-3);
}

TEST(MotionPrimitive, ShapedPrimitiveReproducesDemonstration) {
  const auto demo = testing::make_shaped_demo({0.15, 0.0, 0.1}, {0.0, 0.05, 0.12}, 2.0, 500.0);
  const MotionPrimitive p = MotionPrimitive::fit(demo.times, demo.poses);
  const Trajectory traj = p.generate(demo.poses.front(), kDt);
  ASSERT_EQ(traj.size(), demo.poses.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < traj.size(); ++i) sum += (traj[i].pose.position - demo.poses[i].position).squaredNorm();
  EXPECT_LT(std::sqrt(sum / traj.size()), 1e-3);
  for (const auto& point : traj) ASSERT_NEAR(point.pose.orientation.norm(), 1.0, 1e-12);
}

TEST(MotionPrimitive, WorldTrajectoryFollowsTheMovedObject) {
  const auto demo = testing::make_shaped_demo({0.15, 0.0, 0.1}, {0.0, 0.05, 0.12}, 2.0, 500.0);
  const MotionPrimitive p = MotionPrimitive::fit(demo.times, demo.poses);
  const Pose object_then = Pose::from({0.5, 0.0, 0.8}, Eigen::Quaterniond::Identity());
  const Pose object_now =
      Pose::from({0.4, 0.3, 0.8}, Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ())));
  const Pose start_now = object_now * demo.poses.front();
  const Trajectory world = p.generate_in_world(start_now, object_now, kDt);
  // the same motion relative to the object, wherever the object went
  const Trajectory local = p.generate(demo.poses.front(), kDt);
  ASSERT_EQ(world.size(), local.size());
  for (std::size_t i = 0; i < world.size(); i += 50)
    EXPECT_LT((geometry::express_in(object_now, world[i].pose).position - local[i].pose.position).norm(), 1e-9);
  EXPECT_LT((world.back().pose.position - (object_now * p.goal()).position).norm(), 1e-3);
  EXPECT_GT((world.back().pose.position - (object_then * p.goal()).position).norm(), 0.1);
}

TEST(PrimitiveText, RoundTripIsExact) {
  const auto shaped_demo = testing::make_shaped_demo({0.15, 0.0, 0.1}, {0.0, 0.05, 0.12}, 2.0, 500.0);
  const auto straight_demo =
      testing::make_straight_demo(Pose::identity(), Pose::from({0.1, 0.2, 0.3}, Eigen::Quaterniond::Identity()), 1.0, 100.0);
  for (const auto* demo : {&shaped_demo, &straight_demo}) {
    const MotionPrimitive p = MotionPrimitive::fit(demo->times, demo->poses);
    const std::string text = serialize(p);
    const MotionPrimitive back = deserialize_primitive(text);
    EXPECT_EQ(serialize(back), text);
    EXPECT_EQ(back.kind(), p.kind());
    const Trajectory a = p.generate(Pose::identity(), kDt);
    const Trajectory b = back.generate(Pose::identity(), kDt);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i].pose.position, b[i].pose.position);
  }
}

TEST(PrimitiveText, NamesTheBrokenField) {
  const auto demo =
      testing::make_straight_demo(Pose::identity(), Pose::from({0.1, 0.2, 0.3}, Eigen::Quaterniond::Identity()), 1.0, 100.0);
  std::string text = serialize(MotionPrimitive::fit(demo.times, demo.poses));
  const auto at = text.find("gain ");
  text.replace(at + 5, 1, "x");
  try {
    (void)deserialize_primitive(text);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'gain'"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)deserialize_primitive("octamp-primitive 9 linear"), std::invalid_argument);
  EXPECT_THROW((void)deserialize_primitive("octamp-primitive 1 spline"), std::invalid_argument);
  EXPECT_THROW((void)deserialize_primitive(""), std::invalid_argument);
}

}  // namespace
}  // namespace octamp::motion
