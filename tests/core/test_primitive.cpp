// Primitive selection from the demonstration, the anti-overshoot reach, object-frame mapping,
// and the exact text round trip of parameters.
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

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

// The same shaped primitive run as a plain DMP, without the linear reach to the surveillance area.
MotionPrimitive without_reach(const MotionPrimitive& shaped) {
  ShapedPrimitive plain = *shaped.shaped();
  plain.reach_first = false;
  return MotionPrimitive(plain);
}

// The textbook DMP (every axis's forcing scaled by its new-to-demonstrated amplitude ratio)
// rolled out from `start` to the primitive's goal, as a trajectory.
Trajectory textbook_dmp(const MotionPrimitive& shaped, const Eigen::Vector3d& start, const Eigen::Vector3d& goal) {
  const double tau = shaped.nominal_duration();
  Trajectory out;
  for (const auto& p : shaped.shaped()->position.rollout(start, goal, tau, kDt, tau))
    out.push_back({0.0, Pose::from(p, Eigen::Quaterniond::Identity())});
  return out;
}

TEST(MotionPrimitive, LinearReachRemovesOvershootOfPlainDmpOnFarStart) {
  // z moves 4 cm net but 7 cm out and back: a small amplitude the plain DMP rescales a lot
  const auto demo = testing::make_shaped_demo({0.15, 0.0, 0.1}, {0.0, 0.05, 0.14}, 2.0, 500.0, 0.05, 0.3);
  const MotionPrimitive fitted = MotionPrimitive::fit(demo.times, demo.poses);
  ASSERT_NE(fitted.shaped(), nullptr);
  const MotionPrimitive plain_dmp = without_reach(fitted);

  // far start outside the surveillance sphere: every axis amplitude differs from the demonstration
  const Pose far = Pose::from({0.9, -0.6, 0.7}, demo.poses.front().orientation);
  const Eigen::Vector3d goal = fitted.goal().position;
  const Trajectory with_plain = plain_dmp.generate(far, kDt);
  const Trajectory with_reach = fitted.generate(far, kDt);

  const double textbook_overshoot = overshoot(textbook_dmp(fitted, far.position, goal), demo.poses);
  const double plain_overshoot = overshoot(with_plain, demo.poses);
  const double reach_overshoot = overshoot(with_reach, demo.poses);
  std::printf("far start: overshoot textbook DMP %.4f m, transit (vertical forcing unscaled) %.4f m, reach + DMP %.4f m\n",
              textbook_overshoot, plain_overshoot, reach_overshoot);
  EXPECT_GT(textbook_overshoot, 0.05) << "the textbook DMP should overshoot here, else the test shows nothing";
  EXPECT_LT(plain_overshoot, 0.5 * textbook_overshoot);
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

// How far a trajectory goes past `goal` along the direction of the motion it is asked for,
// start -> goal (<= 0: it never passes the goal in that direction).
double overshoot_past_goal(const Trajectory& traj, const Eigen::Vector3d& start, const Eigen::Vector3d& goal) {
  const Eigen::Vector3d direction = (goal - start).normalized();
  double worst = -std::numeric_limits<double>::infinity();
  for (const auto& p : traj) worst = std::max(worst, (p.pose.position - goal).dot(direction));
  return worst;
}

TEST(MotionPrimitive, LinearReachRemovesOvershootOfPlainDmpOnFarGoal) {
  // z rises 4 cm net with a 7 cm peak: the DMP's per-axis amplitude ratio scales that bump
  const auto demo = testing::make_shaped_demo({0.15, 0.0, 0.1}, {0.0, 0.05, 0.14}, 2.0, 500.0, 0.05, 0.3);
  const MotionPrimitive fitted = MotionPrimitive::fit(demo.times, demo.poses);
  ASSERT_NE(fitted.shaped(), nullptr);
  const MotionPrimitive plain_dmp = without_reach(fitted);

  // Same start as demonstrated (the world frame is the demonstration's object frame), goal 40 cm
  // below the demonstrated one. A primitive's goal lives in the object frame, so a far goal is
  // an object that has moved: world_T_object is the translation from the old goal to the new.
  const Eigen::Vector3d shift(0.0, 0.0, -0.4);
  const Pose world_T_object = Pose::from(shift, Eigen::Quaterniond::Identity());
  const Pose start = demo.poses.front();
  const Eigen::Vector3d demo_goal = fitted.goal().position;
  const Eigen::Vector3d far_goal = demo_goal + shift;
  ASSERT_GT((far_goal - demo_goal).norm(), 0.3);
  const Trajectory with_plain = plain_dmp.generate_in_world(start, world_T_object, kDt);
  const Trajectory with_reach = fitted.generate_in_world(start, world_T_object, kDt);

  // the plain primitive is the textbook position DMP rolled out to the far goal in x and y;
  // its vertical keeps the demonstrated forcing (MotionPrimitive, transits)
  const double tau = fitted.nominal_duration();
  const auto rolled = plain_dmp.shaped()->position.rollout(start.position, far_goal, tau, kDt, tau);
  ASSERT_EQ(rolled.size(), with_plain.size());
  for (std::size_t i = 0; i < rolled.size(); ++i)
    ASSERT_LT((rolled[i] - with_plain[i].pose.position).head<2>().norm(), 1e-9) << i;

  // both arrive
  EXPECT_LT((with_plain.back().pose.position - far_goal).norm(), 1e-3);
  EXPECT_LT((with_reach.back().pose.position - far_goal).norm(), 1e-3);

  Trajectory textbook;
  for (const auto& p : rolled) textbook.push_back({0.0, Pose::from(p, Eigen::Quaterniond::Identity())});
  const double plain_overshoot = overshoot_past_goal(textbook, start.position, far_goal);
  const double reach_overshoot = overshoot_past_goal(with_reach, start.position, far_goal);
  std::printf("far goal: overshoot past the goal along start->goal: textbook DMP %.4f m, linear reach + DMP %.6f m\n",
              plain_overshoot, reach_overshoot);
  EXPECT_GT(plain_overshoot, 0.01) << "the textbook DMP should overshoot here, else the test shows nothing";
  EXPECT_LT(reach_overshoot, 1e-3);

  // the strategy is a straight reach to the moved demonstrated start, then the demonstrated shape
  const Eigen::Vector3d entry = (world_T_object * start).position;
  const Trajectory shape = fitted.generate(start, kDt);
  ASSERT_GT(with_reach.size(), shape.size());
  const std::size_t offset = with_reach.size() - shape.size();
  const Eigen::Vector3d line = (entry - start.position).normalized();
  double off_line = 0.0;
  for (std::size_t i = 0; i < offset; ++i) {
    const Eigen::Vector3d d = with_reach[i].pose.position - start.position;
    off_line = std::max(off_line, (d - d.dot(line) * line).norm());
  }
  EXPECT_LT(off_line, 1e-9);
  EXPECT_LT((with_reach[offset].pose.position - entry).norm(), 2.5e-3);
  double worst = 0.0;
  for (std::size_t i = 0; i < shape.size(); ++i)
    worst = std::max(worst, (with_reach[offset + i].pose.position - (world_T_object * shape[i].pose).position).norm());
  EXPECT_LT(worst, 5e-3);
}

TEST(MotionPrimitive, LinearReachOnFarGoalOvershootsNoMoreThanTheDemonstrationItself) {
  // goal 40 cm above the demonstrated one: now the demonstrated shape itself passes its goal
  // along start->goal (its z peak lies above the goal), so the strategy cannot be at zero; it
  // must stay at what was demonstrated while the plain DMP multiplies it
  const auto demo = testing::make_shaped_demo({0.15, 0.0, 0.1}, {0.0, 0.05, 0.14}, 2.0, 500.0, 0.05, 0.3);
  const MotionPrimitive fitted = MotionPrimitive::fit(demo.times, demo.poses);
  ASSERT_NE(fitted.shaped(), nullptr);
  const MotionPrimitive plain_dmp = without_reach(fitted);
  const Eigen::Vector3d shift(0.0, 0.0, 0.4);
  const Pose world_T_object = Pose::from(shift, Eigen::Quaterniond::Identity());
  const Pose start = demo.poses.front();
  const Eigen::Vector3d far_goal = fitted.goal().position + shift;
  Trajectory demonstrated;  // the demonstration moved with the object
  for (const auto& p : demo.poses) demonstrated.push_back({0.0, world_T_object * p});
  const double own = overshoot_past_goal(demonstrated, start.position, far_goal);
  (void)plain_dmp;
  const double plain_overshoot = overshoot_past_goal(textbook_dmp(fitted, start.position, far_goal), start.position, far_goal);
  const double reach_overshoot =
      overshoot_past_goal(fitted.generate_in_world(start, world_T_object, kDt), start.position, far_goal);
  std::printf("far goal above: demonstration itself %.4f m, textbook DMP %.4f m, linear reach + DMP %.4f m\n", own,
              plain_overshoot, reach_overshoot);
  EXPECT_GT(own, 0.005);
  EXPECT_LT(reach_overshoot, own + 2e-3);
  EXPECT_GT(plain_overshoot, 10.0 * own);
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

// A transit run from wherever the hand is keeps the teacher's lift in metres: started 5 cm
// below the demonstrated start, the textbook DMP scales the vertical forcing by the ratio of the
// drops (here about 0.5) and clears the middle of the path by half as much; the transit keeps
// the demonstrated peak height to within the start offset's decay.
TEST(MotionPrimitive, ATransitFromALowerStartKeepsTheDemonstratedLift) {
  // over 40 cm, 11 cm down overall, with a 15 cm hump in the middle (a carry over a stack)
  std::vector<double> times;
  std::vector<Pose> poses;
  const Eigen::Quaterniond down(0.0, 1.0, 0.0, 0.0);
  for (int i = 0; i <= 740; ++i) {
    const double t = i * 0.005, u = t / 3.7;
    const double s = u * u * (3.0 - 2.0 * u);
    times.push_back(t);
    poses.push_back(Pose::from({0.0, 0.35 * (1.0 - s), 0.30 - 0.11 * s + 0.15 * std::sin(3.14159265358979 * s)}, down));
  }
  const MotionPrimitive fitted = MotionPrimitive::fit(times, poses);
  ASSERT_NE(fitted.shaped(), nullptr);
  const MotionPrimitive transit = without_reach(fitted);
  const Pose lower = Pose::from({0.0, 0.35, 0.25}, down);
  const auto peak_mid = [](const Trajectory& tr) {  // the highest point over the middle 10 cm of y
    double z = -1.0;
    for (const auto& p : tr)
      if (std::abs(p.pose.position.y() - 0.175) < 0.05) z = std::max(z, p.pose.position.z());
    return z;
  };
  double demo_peak = -1.0;
  for (const auto& p : poses)
    if (std::abs(p.position.y() - 0.175) < 0.05) demo_peak = std::max(demo_peak, p.position.z());
  const double transit_peak = peak_mid(transit.generate(lower, kDt));
  const double textbook_peak = peak_mid(textbook_dmp(fitted, lower.position, fitted.goal().position));
  std::printf("lift over the middle: demonstrated %.3f m, transit from 5 cm lower %.3f m, textbook DMP %.3f m\n",
              demo_peak, transit_peak, textbook_peak);
  EXPECT_GT(transit_peak, demo_peak - 0.015);
  EXPECT_LT(textbook_peak, demo_peak - 0.05) << "the textbook DMP should lose the lift, else the test shows nothing";
  EXPECT_LT((transit.generate(lower, kDt).back().pose.position - fitted.goal().position).norm(), 2e-3);
}

}  // namespace
}  // namespace octamp::motion

TEST(ClassifyMotion, NearlyAHalfTurnIsShapedBecauseItsSenseIsAmbiguous) {
  // the same straight position path with a turn about z of 90 and of 170 degrees
  auto turn = [](double total) {
    std::vector<octamp::Pose> poses;
    for (int i = 0; i <= 100; ++i) {
      const double t = i / 100.0;
      poses.push_back({Eigen::Vector3d(0.1 * t, 0, 0), Eigen::Quaterniond(Eigen::AngleAxisd(total * t, Eigen::Vector3d::UnitZ()))});
    }
    return poses;
  };
  EXPECT_EQ(octamp::motion::classify_motion(turn(M_PI / 2.0)), octamp::motion::PrimitiveKind::Linear);
  EXPECT_EQ(octamp::motion::classify_motion(turn(170.0 * M_PI / 180.0)), octamp::motion::PrimitiveKind::Shaped);
}
