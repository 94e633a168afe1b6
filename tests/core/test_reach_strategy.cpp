// The anti-overshoot strategy per segment (GroundingOptions::plain_dmp_outside_area): a shaped
// segment that starts inside the surveillance sphere reaches its demonstrated start first and
// replays the shape unscaled, whether the robot now starts beyond the demonstrated start or
// short of it; one that starts outside runs its DMP from wherever the robot is.
#include <gtest/gtest.h>

#include <cmath>

#include "core/schema/schema_builder.hpp"

namespace {

using namespace octamp;

// a demonstrated segment of `seconds`, 201 samples of path(t) for t in [0, 1], level hand
template <typename Path>
demonstration::Segment segment(bool inside, double seconds, Path path) {
  demonstration::Segment s;
  s.inside_area = inside;
  for (int i = 0; i <= 200; ++i) {
    const double t = i / 200.0;
    s.times.push_back(seconds * t);
    s.poses.push_back({path(t), Eigen::Quaterniond::Identity()});
  }
  return s;
}

// an arc from (0.15, 0, 0.1) over to (0, 0, 0.02) in the object frame, bulging up: shaped
demonstration::Segment arc(bool inside) {
  return segment(inside, 2.0, [](double t) {
    return Eigen::Vector3d(0.15 * (1.0 - t), 0.0, 0.1 - 0.08 * t + 0.08 * std::sin(M_PI * t));
  });
}

// straight down from 19 cm above the object to the grasp: point-to-point
demonstration::Segment descent(bool inside) {
  return segment(inside, 1.5, [](double t) { return Eigen::Vector3d(0.0, 0.0, 0.19 - 0.17 * t); });
}

double highestZ(const motion::Trajectory& t) {
  double z = -1e9;
  for (const auto& p : t) z = std::max(z, p.pose.position.z());
  return z;
}

}  // namespace

TEST(ReachStrategy, InsideSegmentsReachTheDemonstratedStartOutsideOnesDoNot) {
  const schema::Schema abstract = schema::make_abstract_schema("m", "cup", {});
  const schema::Schema s = schema::ground_schema(abstract, {arc(true), arc(false)});
  const auto* inside = s.root.children[0].primitive->shaped();
  const auto* outside = s.root.children[1].primitive->shaped();
  ASSERT_NE(inside, nullptr);
  ASSERT_NE(outside, nullptr);
  EXPECT_TRUE(inside->reach_first);
  EXPECT_FALSE(outside->reach_first);
  schema::GroundingOptions both;
  both.plain_dmp_outside_area = false;
  EXPECT_TRUE(schema::ground_schema(abstract, {arc(false)}, both).root.children[0].primitive->shaped()->reach_first);
}

TEST(ReachStrategy, ReachFirstKeepsTheShapeFromStartsOnEitherSide) {
  const schema::Schema s = schema::ground_schema(schema::make_abstract_schema("m", "cup", {}), {arc(true)});
  const motion::MotionPrimitive& p = *s.root.children[0].primitive;
  const double demonstrated_peak = highestZ(p.generate({Eigen::Vector3d(0.15, 0, 0.1), Eigen::Quaterniond::Identity()}, 0.01));
  // the robot beyond the demonstrated start (farther from the goal) and short of it: the motion
  // first comes to the demonstrated start, then draws the demonstrated arc unscaled
  const Eigen::Vector3d start(0.15, 0, 0.1);
  for (const Eigen::Vector3d& from : {Eigen::Vector3d(0.30, 0.05, 0.16), Eigen::Vector3d(0.05, -0.03, 0.06)}) {
    const motion::Trajectory t = p.generate({from, Eigen::Quaterniond::Identity()}, 0.01);
    std::size_t at = t.size();
    for (std::size_t i = 0; i < t.size() && at == t.size(); ++i)
      if ((t[i].pose.position - start).norm() < 0.003) at = i;
    ASSERT_LT(at, t.size()) << "never passes the demonstrated start from " << from.transpose();
    const motion::Trajectory after(t.begin() + static_cast<std::ptrdiff_t>(at), t.end());
    EXPECT_NEAR(highestZ(after), demonstrated_peak, 0.005) << "from " << from.transpose();
    EXPECT_LT((t.back().pose.position - Eigen::Vector3d(0, 0, 0.02)).norm(), 0.003) << "from " << from.transpose();
  }
}


TEST(ReachStrategy, ALinearDescentLearnedInsideTheSphereComesInFromItsDemonstratedStart) {
  // the stacking failure this guards against: a descent onto a tower learned with the hand
  // straight above it, replayed with the hand 18 cm to the side (a tower on another part): the
  // decay's straight line cut down through the top box's side and knocked the tower over
  const schema::Schema s = schema::ground_schema(schema::make_abstract_schema("m", "box", {}), {descent(true), descent(false)});
  const motion::MotionPrimitive& inside = *s.root.children[0].primitive;
  ASSERT_NE(inside.linear(), nullptr);
  EXPECT_TRUE(inside.linear()->entry_first);
  EXPECT_FALSE(s.root.children[1].primitive->linear()->entry_first) << "a transit has no demonstrated start that matters";
  const motion::Trajectory t = inside.generate({Eigen::Vector3d(0.0, 0.18, 0.19), Eigen::Quaterniond::Identity()}, 0.01);
  // until the hand is within 2 cm of the object's axis it stays up at the demonstrated height
  for (const auto& p : t) {
    if (p.pose.position.head<2>().norm() > 0.02) {
      EXPECT_GT(p.pose.position.z(), 0.17) << p.time;
    }
  }
  EXPECT_NEAR((t.back().pose.position - Eigen::Vector3d(0.0, 0.0, 0.02)).norm(), 0.0, 0.01);
  // from near the demonstrated start it is the plain decay, sample for sample
  const Pose near{Eigen::Vector3d(0.01, 0.0, 0.185), Eigen::Quaterniond::Identity()};
  const motion::Trajectory direct = inside.generate(near, 0.01);
  const motion::Trajectory plain = s.root.children[1].primitive->generate(near, 0.01);
  ASSERT_EQ(direct.size(), plain.size());
  EXPECT_TRUE(direct.back().pose.position.isApprox(plain.back().pose.position));
  // the entry survives the database's text format; version-1 text (no entry) still reads
  const motion::MotionPrimitive back = motion::deserialize_primitive(motion::serialize(inside));
  ASSERT_NE(back.linear(), nullptr);
  EXPECT_TRUE(back.linear()->entry_first);
  ASSERT_TRUE(back.linear()->entry.has_value());
  EXPECT_TRUE(back.linear()->entry->parameters().goal.position.isApprox(Eigen::Vector3d(0, 0, 0.19)));
  std::string v1 = motion::serialize(*s.root.children[1].primitive);
  v1 = v1.substr(0, v1.find("entry_first"));
  v1.replace(v1.find("octamp-primitive 2"), 18, "octamp-primitive 1");
  const motion::MotionPrimitive old = motion::deserialize_primitive(v1);
  ASSERT_NE(old.linear(), nullptr);
  EXPECT_FALSE(old.linear()->entry_first);
}
