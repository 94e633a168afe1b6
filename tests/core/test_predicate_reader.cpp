// Object-centered predicates from synthetic geometry: every relation, both orientations of a
// cup, covering, holding, water, and robustness to jitter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/predicates/predicate_reader.hpp"

using namespace octamp;
using predicates::Observation;
using predicates::ObservedContact;
using predicates::ObservedObject;
using predicates::Side;

namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Quaterniond yaw(double rad) { return Eigen::Quaterniond(Eigen::AngleAxisd(rad, Eigen::Vector3d::UnitZ())); }
Eigen::Quaterniond flipped(double yaw_rad = 0) {
  return yaw(yaw_rad) * Eigen::Quaterniond(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()));
}

/// A cell with three 0.2 m wide parts along y, as the scenes have them.
Observation cell() {
  Observation o;
  o.parts = {{"tablel", Eigen::AlignedBox2d(Eigen::Vector2d(0.3, 0.1), Eigen::Vector2d(0.7, 0.3))},
             {"tablem", Eigen::AlignedBox2d(Eigen::Vector2d(0.3, -0.1), Eigen::Vector2d(0.7, 0.1))},
             {"tabler", Eigen::AlignedBox2d(Eigen::Vector2d(0.3, -0.3), Eigen::Vector2d(0.7, -0.1))}};
  return o;
}

ObservedObject box(const std::string& name, Eigen::Vector3d centre, Eigen::Quaterniond q = Eigen::Quaterniond::Identity()) {
  return {name, geometry::Pose::from(centre, q),
          Eigen::AlignedBox3d(Eigen::Vector3d(-0.025, -0.025, -0.025), Eigen::Vector3d(0.025, 0.025, 0.025)), false};
}

ObservedObject cup(const std::string& name, Eigen::Vector3d origin, Eigen::Quaterniond q) {
  // cup frame origin at the centre of its bottom, opening at +z
  return {name, geometry::Pose::from(origin, q),
          Eigen::AlignedBox3d(Eigen::Vector3d(-0.04, -0.04, 0.0), Eigen::Vector3d(0.04, 0.04, 0.09)), true};
}

/// Four corner contacts of an object resting on the table at (x, y).
void rest_on_table(Observation& o, const std::string& obj, double x, double y, double half = 0.02) {
  for (double dx : {-half, half})
    for (double dy : {-half, half}) o.contacts.push_back({obj, "table", {x + dx, y + dy, 0.0}, -Eigen::Vector3d::UnitZ(), -0.0001});
}

bool has(const std::vector<std::string>& facts, const std::string& f) {
  return std::find(facts.begin(), facts.end(), f) != facts.end();
}

}  // namespace

TEST(PredicateReader, SideOfFollowsTheObjectFrame) {
  const auto up = geometry::Pose::identity();
  EXPECT_EQ(predicates::side_of(up, Eigen::Vector3d::UnitZ()), Side::Top);
  EXPECT_EQ(predicates::side_of(up, -Eigen::Vector3d::UnitZ()), Side::Bottom);
  EXPECT_EQ(predicates::side_of(up, Eigen::Vector3d::UnitX()), Side::PlusX);
  EXPECT_EQ(predicates::side_of(up, -Eigen::Vector3d::UnitX()), Side::MinusX);
  EXPECT_EQ(predicates::side_of(up, Eigen::Vector3d::UnitY()), Side::PlusY);
  EXPECT_EQ(predicates::side_of(up, -Eigen::Vector3d::UnitY()), Side::MinusY);
  const auto down = geometry::Pose::from(Eigen::Vector3d::Zero(), flipped());
  EXPECT_EQ(predicates::side_of(down, Eigen::Vector3d::UnitZ()), Side::Bottom);
  EXPECT_EQ(predicates::side_of(down, -Eigen::Vector3d::UnitZ()), Side::Top);
  EXPECT_EQ(predicates::side_of(down, Eigen::Vector3d::UnitY()), Side::MinusY);  // flipped about x
  // turned by 90 degrees of yaw, the world's +x leaves the object by its -y side
  const auto turned = geometry::Pose::from(Eigen::Vector3d::Zero(), yaw(kPi / 2));
  EXPECT_EQ(predicates::side_of(turned, Eigen::Vector3d::UnitX()), Side::MinusY);
  EXPECT_EQ(predicates::side_of(turned, Eigen::Vector3d::UnitY()), Side::PlusX);
  // the best-matching normal wins: mostly +x with some -z is still the +x side
  EXPECT_EQ(predicates::side_of(up, Eigen::Vector3d(0.8, 0.1, -0.5)), Side::PlusX);
  for (Side s : {Side::PlusX, Side::MinusX, Side::PlusY, Side::MinusY}) EXPECT_TRUE(predicates::is_lateral(s));
  EXPECT_FALSE(predicates::is_lateral(Side::Top));
  EXPECT_FALSE(predicates::is_lateral(Side::Bottom));
}

TEST(PredicateReader, EachLateralSideOfABoxGivesTheSideRelation) {
  // blueb touches whiteb's +x, -x, +y and -y side in turn (the contact normal points from
  // whiteb to blueb): each gives (side whiteb blueb) and (side blueb whiteb), whiteb is no
  // longer (side whiteb air), and top and bottom stay as they were. The domains have one
  // lateral relation, so the four sides give the same facts; side_of tells them apart.
  const std::vector<Eigen::Vector3d> directions{Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(),
                                                Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitY()};
  for (const Eigen::Vector3d& d : directions) {
    for (const double whiteb_yaw : {0.0, kPi / 2, 0.3}) {
      Observation o = cell();
      const Eigen::Vector3d w(0.5, 0.0, 0.025);
      const Eigen::Vector3d b = w + 0.05 * d;
      o.objects = {box("whiteb", w, yaw(whiteb_yaw)), box("blueb", b)};
      o.parts[1].region = Eigen::AlignedBox2d(Eigen::Vector2d(0.3, -0.2), Eigen::Vector2d(0.7, 0.2));
      o.parts[0].region = Eigen::AlignedBox2d(Eigen::Vector2d(0.3, 0.2), Eigen::Vector2d(0.7, 0.4));
      o.parts[2].region = Eigen::AlignedBox2d(Eigen::Vector2d(0.3, -0.4), Eigen::Vector2d(0.7, -0.2));
      rest_on_table(o, "whiteb", w.x(), w.y(), 0.01);
      rest_on_table(o, "blueb", b.x(), b.y(), 0.01);
      o.contacts.push_back({"whiteb", "blueb", w + 0.025 * d, d, -0.0001});
      const auto f = predicates::read_facts(o, predicates::Vocabulary::pouring());
      const std::string where = "direction " + std::to_string(d.x()) + "," + std::to_string(d.y()) +
                                " yaw " + std::to_string(whiteb_yaw);
      EXPECT_TRUE(has(f, "(side whiteb blueb)")) << where;
      EXPECT_TRUE(has(f, "(side blueb whiteb)")) << where;
      EXPECT_FALSE(has(f, "(side whiteb air)")) << where;
      EXPECT_FALSE(has(f, "(side blueb air)")) << where;
      EXPECT_TRUE(has(f, "(on whiteb air)")) << where;
      EXPECT_TRUE(has(f, "(under whiteb tablem)")) << where;
      EXPECT_FALSE(has(f, "(on whiteb blueb)")) << where;
      EXPECT_FALSE(has(f, "(under whiteb blueb)")) << where;
    }
  }
}

TEST(PredicateReader, StackOfBoxesOnParts) {
  Observation o = cell();
  o.objects = {box("whiteb", {0.5, 0.0, 0.025}), box("greenb", {0.5, 0.0, 0.075}), box("blueb", {0.5, 0.2, 0.025})};
  rest_on_table(o, "whiteb", 0.5, 0.0);
  rest_on_table(o, "blueb", 0.5, 0.2);
  o.contacts.push_back({"whiteb", "greenb", {0.5, 0.0, 0.05}, Eigen::Vector3d::UnitZ(), -0.0002});
  const auto f = predicates::read_facts(o, predicates::Vocabulary::stacking());
  const std::vector<std::string> expected = {
      "(in hand air)",          "(on blueb air)",         "(on greenb air)",    "(on tablel blueb)",
      "(on tablem whiteb)",     "(on tabler air)",        "(on whiteb greenb)", "(under blueb tablel)",
      "(under greenb whiteb)",  "(under whiteb tablem)"};
  EXPECT_EQ(f, expected);
}

TEST(PredicateReader, CupOrientationFallsOutOfTheSides) {
  Observation o = cell();
  o.objects = {cup("whitec", {0.5, 0.0, 0.0}, Eigen::Quaterniond::Identity()), cup("redc", {0.5, 0.2, 0.09}, flipped())};
  rest_on_table(o, "whitec", 0.5, 0.0, 0.03);
  rest_on_table(o, "redc", 0.5, 0.2, 0.03);
  const auto f = predicates::read_facts(o, predicates::Vocabulary::pouring());
  EXPECT_TRUE(has(f, "(under whitec tablem)"));
  EXPECT_TRUE(has(f, "(on tablem whitec)"));
  EXPECT_TRUE(has(f, "(on whitec air)"));
  EXPECT_TRUE(has(f, "(side whitec air)"));
  EXPECT_TRUE(has(f, "(on redc tablel)"));  // upside down: its top touches the part
  EXPECT_TRUE(has(f, "(on tablel redc)"));
  EXPECT_TRUE(has(f, "(under redc air)"));
  EXPECT_FALSE(has(f, "(under redc tablel)"));
}

TEST(PredicateReader, EverySideOfABox) {
  Observation o = cell();
  o.objects = {box("whiteb", {0.5, 0.0, 0.025}), box("blueb", {0.5, 0.05, 0.025})};
  rest_on_table(o, "whiteb", 0.5, 0.0, 0.01);
  rest_on_table(o, "blueb", 0.5, 0.05, 0.01);
  o.parts[0].region = Eigen::AlignedBox2d(Eigen::Vector2d(0.3, 0.03), Eigen::Vector2d(0.7, 0.3));
  o.parts[1].region = Eigen::AlignedBox2d(Eigen::Vector2d(0.3, -0.1), Eigen::Vector2d(0.7, 0.03));
  o.contacts.push_back({"whiteb", "blueb", {0.5, 0.025, 0.025}, Eigen::Vector3d::UnitY(), -0.0001});
  const auto f = predicates::read_facts(o, predicates::Vocabulary::pouring());
  EXPECT_TRUE(has(f, "(side whiteb blueb)"));
  EXPECT_TRUE(has(f, "(side blueb whiteb)"));
  // a box lying on its side: its lateral side touches the part, top and bottom are free
  Observation lying = cell();
  lying.objects = {box("whiteb", {0.5, 0.0, 0.025}, Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX())))};
  rest_on_table(lying, "whiteb", 0.5, 0.0);
  const auto g = predicates::read_facts(lying, predicates::Vocabulary::pouring());
  EXPECT_TRUE(has(g, "(side whiteb tablem)"));
  EXPECT_TRUE(has(g, "(on whiteb air)"));
  EXPECT_TRUE(has(g, "(under whiteb air)"));
}

TEST(PredicateReader, OneTiltedTableContactDoesNotTurnTheBox) {
  // four table contacts of an upright box, the last one at an edge with a mostly sideways
  // normal (as a settling corner gives): the box still stands on its bottom
  Observation o = cell();
  o.objects = {box("whiteb", {0.5, 0.0, 0.025})};
  rest_on_table(o, "whiteb", 0.5, 0.0);
  o.contacts.push_back({"whiteb", "table", {0.52, 0.02, 0.0}, Eigen::Vector3d(0.9, 0.0, -0.43).normalized(), -0.0001});
  const auto f = predicates::read_facts(o, predicates::Vocabulary::pouring());
  EXPECT_TRUE(has(f, "(under whiteb tablem)"));
  EXPECT_TRUE(has(f, "(side whiteb air)"));
  EXPECT_FALSE(has(f, "(side whiteb tablem)"));
}

TEST(PredicateReader, CoveredBottleAndWater) {
  Observation o = cell();
  ObservedObject bottle{"bottle", geometry::Pose::from({0.5, -0.2, 0.0}, Eigen::Quaterniond::Identity()),
                        Eigen::AlignedBox3d(Eigen::Vector3d(-0.035, -0.035, 0.0), Eigen::Vector3d(0.035, 0.035, 0.2)), false};
  ObservedObject red = cup("redc", {0.5, -0.2, 0.2 + 0.09 - 0.005}, flipped());  // rim below the bottle's mouth
  o.objects = {bottle, red, cup("whitec", {0.5, 0.0, 0.0}, Eigen::Quaterniond::Identity())};
  rest_on_table(o, "bottle", 0.5, -0.2, 0.03);
  rest_on_table(o, "whitec", 0.5, 0.0, 0.03);
  o.contacts.push_back({"bottle", "redc", {0.5, -0.2, 0.2}, Eigen::Vector3d::UnitZ(), -0.0001});
  o.particles_inside = {{"whitec", 30}, {"bottle", 2}};
  const auto f = predicates::read_facts(o, predicates::Vocabulary::pouring());
  EXPECT_TRUE(has(f, "(on bottle redc)"));
  EXPECT_TRUE(has(f, "(on redc bottle)"));
  EXPECT_TRUE(has(f, "(in redc bottle)"));
  EXPECT_TRUE(has(f, "(under redc air)"));
  EXPECT_TRUE(has(f, "(in whitec water)"));
  EXPECT_FALSE(has(f, "(in bottle water)"));  // two beads are not water in the bottle
  EXPECT_FALSE(has(f, "(in whitec redc)"));
  EXPECT_TRUE(has(f, "(on tablel air)"));
}

TEST(PredicateReader, HeldObjectRelatesToTheHandBySideFacingTheGrasp) {
  Observation o = cell();
  o.objects = {box("whiteb", {0.5, 0.0, 0.3})};
  o.held = "whiteb";
  o.hand_position = {0.5, 0.0, 0.34};  // a top grasp: the fingers pinch lateral faces from above
  o.contacts.push_back({"hand", "whiteb", {0.5, 0.025, 0.3}, -Eigen::Vector3d::UnitY(), -0.0005});
  const auto top = predicates::read_facts(o, predicates::Vocabulary::stacking());
  EXPECT_TRUE(has(top, "(on whiteb hand)"));
  EXPECT_TRUE(has(top, "(in hand whiteb)"));
  EXPECT_TRUE(has(top, "(under whiteb air)"));
  EXPECT_TRUE(has(top, "(on tablem air)"));
  o.hand_position = {0.5, -0.06, 0.3};  // a side grasp
  const auto side = predicates::read_facts(o, predicates::Vocabulary::pouring());
  EXPECT_TRUE(has(side, "(side whiteb hand)"));
  EXPECT_TRUE(has(side, "(on whiteb air)"));
  EXPECT_FALSE(has(side, "(in hand air)"));
}

TEST(PredicateReader, JitterDoesNotChangeTheFacts) {
  auto scene = [](double dx, double dy, double yaw_rad, double tilt) {
    Observation o = cell();
    const Eigen::Quaterniond q = yaw(yaw_rad) * Eigen::Quaterniond(Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX()));
    o.objects = {box("whiteb", {0.5 + dx, dy, 0.025}, q), box("greenb", {0.5 + dx, dy, 0.075}, q)};
    rest_on_table(o, "whiteb", 0.5 + dx, dy);
    o.contacts.push_back({"whiteb", "greenb", {0.5 + dx, dy, 0.05}, q * Eigen::Vector3d::UnitZ(), -0.0003});
    o.contacts.push_back({"whiteb", "greenb", {0.5 + dx, dy, 0.05}, Eigen::Vector3d::UnitZ(), 0.01});  // too far apart
    return predicates::read_facts(o, predicates::Vocabulary::stacking());
  };
  const auto reference = scene(0, 0, 0, 0);
  for (double dx : {-0.01, 0.01})
    for (double dy : {-0.01, 0.01})
      for (double y : {-15.0, 15.0}) EXPECT_EQ(scene(dx, dy, y * kPi / 180, 0.02), reference);
}

TEST(PredicateReader, ReportsUnattributableContacts) {
  Observation o = cell();
  o.objects = {box("whiteb", {0.9, 0.0, 0.025})};
  rest_on_table(o, "whiteb", 0.9, 0.0);
  EXPECT_THROW((void)predicates::read_facts(o, predicates::Vocabulary::stacking()), predicates::PredicateError);
  Observation u = cell();
  u.contacts.push_back({"ghost", "table", {0.5, 0, 0}, -Eigen::Vector3d::UnitZ(), 0});
  try {
    (void)predicates::read_facts(u, predicates::Vocabulary::stacking());
    FAIL();
  } catch (const predicates::PredicateError& e) {
    EXPECT_NE(std::string(e.what()).find("'ghost'"), std::string::npos);
  }
}
