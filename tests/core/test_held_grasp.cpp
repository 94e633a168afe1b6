// The grasp a schema began with and the correction a replay maps its motion through: the held
// object retraces the demonstrated object path whatever side or height the hand holds it by now,
// up to the object's own symmetry; and the learner takes the grasp from the record.
#include <gtest/gtest.h>

#include <cmath>

#include "core/schema/held_grasp.hpp"
#include "core/schema/schema_builder.hpp"

namespace octamp::schema {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Quaterniond about_z(double a) { return Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ())); }
Eigen::Quaterniond about_y(double a) { return Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY())); }

void expect_near(const Pose& a, const Pose& b, double tol = 1e-9) {
  EXPECT_LT((a.position - b.position).norm(), tol) << a.position.transpose() << " vs " << b.position.transpose();
  EXPECT_LT(geometry::angle_between(a.orientation, b.orientation), tol);
}

// a side grasp: the hand 2 cm out from the cup's axis along -x, approach (tool z) along +x,
// 6 cm up its wall
Pose side_grasp(double around) {
  const Pose object_T_hand = Pose::from(about_z(around) * Eigen::Vector3d(-0.02, 0.0, 0.06),
                                        about_z(around) * about_y(kPi / 2.0));
  return object_T_hand.inverse();  // hand_T_object
}

TEST(HeldGrasp, TheSameGraspNeedsNoCorrection) {
  const Pose cup = Pose::from({0.05, -0.02, 0.0}, about_z(0.2));
  const HeldGrasp demo{side_grasp(0.0), cup};
  for (auto m : {GraspMapping::Hand, GraspMapping::Object, GraspMapping::TurnedObject}) {
    const GraspCorrection c = grasp_correction(demo, side_grasp(0.0), cup, kPi / 6.0, m);
    expect_near(c.grasp, Pose::identity());
    expect_near(c.turn, Pose::identity());
  }
}

// The case that failed in the pouring comparison: the cup taken 90 degrees round from where
// the demonstration took it. The corrected path starts at the hand as it is and carries the
// cup exactly along the demonstrated cup path (turned over here), with the hand on its side.
TEST(HeldGrasp, AGraspFromAnotherSideCarriesTheObjectAlongTheDemonstratedPath) {
  const Pose cup = Pose::from({0.05, -0.02, 0.12}, about_z(0.2));
  const HeldGrasp demo{side_grasp(0.0), cup};
  const Pose now_grasp = side_grasp(kPi / 2.0);
  const Pose d = grasp_correction(demo, now_grasp, cup, kPi / 6.0).grasp;
  const Pose demo_hand_start = cup * demo.hand_T_object.inverse();
  const Pose hand_now = cup * now_grasp.inverse();
  expect_near(demo_hand_start * d, hand_now);
  // any later hand pose of the demonstration: the object goes where the demonstration's went
  const Pose turned = Pose::from({0.1, 0.05, 0.2}, about_y(kPi) * about_z(0.7));
  const Pose demo_hand_later = turned * demo.hand_T_object.inverse();
  expect_near(demo_hand_later * d * now_grasp, turned);
  // and the hand is then on the cup's other side: a quarter turn round its axis from the demo's
  EXPECT_NEAR(geometry::angle_between((demo_hand_later * d).orientation, demo_hand_later.orientation), kPi / 2.0, 1e-9);
}

// A grasp lower on the wall puts the object down at the demonstrated height, not 3 cm lower.
TEST(HeldGrasp, AGraspAtAnotherHeightKeepsTheObjectsHeight) {
  const Pose cup = Pose::from({0.0, 0.0, 0.1}, about_z(0.0));
  const HeldGrasp demo{side_grasp(0.0), cup};
  Pose lower = side_grasp(0.0).inverse();
  lower.position.z() -= 0.03;
  const Pose now_grasp = lower.inverse();
  const Pose d = grasp_correction(demo, now_grasp, cup, kPi / 6.0).grasp;
  const Pose put_down = Pose::from({0.0, 0.1, 0.0}, Eigen::Quaterniond::Identity());
  expect_near(put_down * demo.hand_T_object.inverse() * d * now_grasp, put_down);
}

// The object itself turned about its axis: the correction turns it back only by what its shape
// cannot tell from no turn (a 12-sided cup: 30 degree steps; no symmetry: not at all).
TEST(HeldGrasp, TheObjectsOwnTurnIsMatchedOnlyUpToItsSymmetry) {
  const Pose cup_demo = Pose::from({0.0, 0.0, 0.1}, about_z(0.0));
  const HeldGrasp demo{side_grasp(0.0), cup_demo};
  // the cup stands 40 degrees turned, held by the same hand-to-cup transform
  const Pose cup_now = Pose::from({0.0, 0.0, 0.1}, about_z(40.0 * kPi / 180.0));
  const Pose path = Pose::from({0.2, 0.0, 0.3}, about_y(1.0));
  const auto carried = [&](double symmetry) {
    const Pose d = grasp_correction(demo, demo.hand_T_object, cup_now, symmetry).grasp;
    return path * demo.hand_T_object.inverse() * d * demo.hand_T_object;
  };
  // the object then follows path * S with S the symmetric turn nearest 40 degrees
  expect_near(carried(kPi / 6.0), path * Pose::from(Eigen::Vector3d::Zero(), about_z(kPi / 6.0)));
  expect_near(carried(kPi / 2.0), path);  // a box: 40 degrees rounds to none
  expect_near(carried(0.0), path);        // no symmetry stated: none used
}

// The hand mapping replays the TCP path as stored, whatever the grasp.
TEST(HeldGrasp, TheHandMappingChangesNothing) {
  const Pose cup = Pose::from({0.05, -0.02, 0.12}, about_z(0.2));
  const GraspCorrection c = grasp_correction(HeldGrasp{side_grasp(0.0), cup}, side_grasp(1.0), cup, kPi / 6.0,
                                             GraspMapping::Hand);
  expect_near(c.grasp, Pose::identity());
  expect_near(c.turn, Pose::identity());
}

// The turned mapping: taken 90 degrees round, the demonstrated hand path is performed turned
// 90 degrees about the target's vertical (the same motion relative to the hand's approach);
// the object goes along the turned object path. A grasp from above has no side: no turn.
TEST(HeldGrasp, TheTurnedMappingPerformsTheDemonstrationFromTheNewSide) {
  const Pose cup = Pose::from({0.0, 0.0, 0.12}, about_z(0.2));
  const HeldGrasp demo{side_grasp(0.0), cup};
  const Pose now_grasp = side_grasp(kPi / 2.0);
  const GraspCorrection c = grasp_correction(demo, now_grasp, cup, kPi / 6.0, GraspMapping::TurnedObject);
  EXPECT_NEAR(geometry::angle_between(c.turn.orientation, Eigen::Quaterniond::Identity()), kPi / 2.0, 1e-9);
  expect_near(c.grasp, Pose::identity());  // the same grasp seen from the turned side
  const Pose demo_hand_start = cup * demo.hand_T_object.inverse();
  expect_near(c.turn * demo_hand_start * c.grasp, cup * now_grasp.inverse());
  const Pose later = Pose::from({0.1, 0.05, 0.2}, about_y(kPi) * about_z(0.7)) * demo.hand_T_object.inverse();
  expect_near(c.turn * later * c.grasp, c.turn * later);

  const Pose from_above = Pose::from({0.0, 0.0, -0.05}, about_y(kPi));  // tool z pointing down
  const GraspCorrection top = grasp_correction(HeldGrasp{from_above, cup}, from_above, cup, kPi / 6.0,
                                               GraspMapping::TurnedObject);
  expect_near(top.turn, Pose::identity());
}

TEST(HeldGrasp, TextRoundTripsToTheBitAndRefusesDamage) {
  const HeldGrasp g{Pose::from({0.1, 1e-17, -3.25}, Eigen::Quaterniond(0.3, 0.4, -0.5, 0.7)),
                    Pose::from({1.0 / 3.0, 2.0, 0.0}, about_z(0.123456789))};
  const HeldGrasp back = parse_held_grasp(serialize(g));
  EXPECT_EQ(back, g);
  EXPECT_EQ(serialize(back), serialize(g));
  const auto error = [](const std::string& text) {
    try {
      (void)parse_held_grasp(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(error("0 0 0 1 0 0 0 0 0 0 1 0 0").find("14 numbers"), std::string::npos);
  EXPECT_NE(error("0 0 0 1 0 0 0 0 0 0 1 0 0 0 5").find("found 15"), std::string::npos);
  EXPECT_NE(error("0 0 nan 1 0 0 0 0 0 0 1 0 0 0").find("not finite"), std::string::npos);
  EXPECT_NE(error("0 0 0 1 0 0 0 0 0 0 1 0 0 x").find("'x' is not a number"), std::string::npos);
  EXPECT_NE(error("0 0 0 1 0 0 0 0 0 0 1 0 0 0.5").find("target orientation"), std::string::npos);
  EXPECT_NE(error("0 0 0 0 0 0 0 0 0 0 1 0 0 0").find("hand orientation"), std::string::npos);
}

// The learner: a record that began with the cup between the fingers gives the schema the grasp
// at its first sample; one that began empty-handed gives none; a held object without a track is
// a broken record.
TEST(HeldGrasp, TheLearnerTakesTheGraspFromTheRecordsFirstSample) {
  demonstration::DemonstrationRecord record;
  record.target_object = "tablel";
  record.source = "test";
  const Pose table = Pose::from({0.6, 0.3, 0.4}, Eigen::Quaterniond::Identity());
  demonstration::ObjectTrack cup{"whitec", {}};
  const Pose grasp = side_grasp(0.3);
  for (int i = 0; i <= 200; ++i) {
    demonstration::DemonstrationSample s;
    s.time = i * 0.005;
    const Pose object = Pose::from({0.6 - 0.3 * i / 200.0, 0.3, 0.6 - 0.15 * i / 200.0}, about_y(kPi * i / 200.0));
    s.end_effector = object * grasp.inverse();
    s.target = table;
    if (i == 200) s.gripper = motion::GripperCommand::Open;
    record.samples.push_back(s);
    cup.poses.push_back(object);
  }
  record.others.push_back(cup);
  const Schema abstract = make_abstract_schema("place_side_whitec", "tablel", {"on(whitec, tablel)"});

  const Schema empty_handed = learn_from_demonstration(abstract, record);
  EXPECT_FALSE(empty_handed.held.has_value());

  record.held_object = "whitec";
  const Schema held = learn_from_demonstration(abstract, record);
  ASSERT_TRUE(held.held.has_value());
  expect_near(held.held->hand_T_object, grasp);
  expect_near(held.held->target_T_object, table.inverse() * cup.poses.front());
  EXPECT_FALSE(held == empty_handed) << "the grasp is part of what a schema is";

  record.held_object = "redc";
  EXPECT_THROW(record.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace octamp::schema
