// Disturbances: the text form, and a displacement realised by the physics (objects slid along
// the table by a tracking force, never moved by hand) on the paper's objects.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>

#include "core/execution/execution_report.hpp"
#include "core/scenario/scenario_spec.hpp"
#include "core/statespace/initial_states.hpp"
#include "sim/control/robot.hpp"
#include "sim/execution/disturbance_draw.hpp"
#include "sim/execution/execution_loop.hpp"
#include "sim/execution/perturbation.hpp"
#include "sim/scenario/scenario_realiser.hpp"
#include "sim/scenario/task_scene.hpp"
#include "sim/teaching/teaching_oracle.hpp"
#include "tests/scratch_path.hpp"

namespace {

using namespace octamp;

const sim::TaskScene& pouringScene() {
  static const sim::TaskScene scene(scenario::load_task_scenario("pouring", OCTAMP_SOURCE_DIR));
  return scene;
}

std::string parseError(const std::string& text) {
  try {
    (void)sim::parse_perturbation(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

double tiltDegrees(const Pose& pose) {
  const double up = std::abs((pose.orientation * Eigen::Vector3d::UnitZ()).z());
  return std::acos(std::min(1.0, up)) * 180.0 / std::numbers::pi;
}

double yawOf(const Pose& pose) {
  const Eigen::Vector3d x = pose.orientation * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

TEST(Perturbation, ADisplacementIsReadInMetresAndDegreesOverHalfASecond) {
  const sim::Perturbation p = sim::parse_perturbation("redc:move=0.05,-0.02,30@near=0.2");
  EXPECT_EQ(p.object, "redc");
  ASSERT_TRUE(p.move.has_value());
  EXPECT_DOUBLE_EQ(p.move->shift.x(), 0.05);
  EXPECT_DOUBLE_EQ(p.move->shift.y(), -0.02);
  EXPECT_NEAR(p.move->yaw, std::numbers::pi / 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(p.duration, 0.5);
  ASSERT_TRUE(p.near.has_value());
  EXPECT_DOUBLE_EQ(*p.near, 0.2);

  const sim::Perturbation q = sim::parse_perturbation("bottle:move=0,0.04:0.8@action=3");
  ASSERT_TRUE(q.move.has_value());
  EXPECT_DOUBLE_EQ(q.move->yaw, 0.0);
  EXPECT_DOUBLE_EQ(q.duration, 0.8);
  ASSERT_TRUE(q.at_action.has_value());
  EXPECT_EQ(*q.at_action, 3);
  EXPECT_FALSE(q.at_time.has_value());

  // the force form is read as before
  const sim::Perturbation f = sim::parse_perturbation("whiteb:0,6,0:0.1@t=2");
  EXPECT_FALSE(f.move.has_value());
  EXPECT_DOUBLE_EQ(f.force.y(), 6.0);
  EXPECT_DOUBLE_EQ(f.duration, 0.1);
}

TEST(Perturbation, BadDisplacementsAndTriggersNameWhatIsWrong) {
  EXPECT_NE(parseError("redc:move=0.05@t=1").find("move=DX,DY"), std::string::npos);
  EXPECT_NE(parseError("redc:move=0.05,0,1,2@t=1").find("move=DX,DY"), std::string::npos);
  EXPECT_NE(parseError("redc:move=0.6,0@t=1").find("at most 0.5 m"), std::string::npos);
  EXPECT_NE(parseError("redc:move=0,0,200@t=1").find("180 degrees"), std::string::npos);
  EXPECT_NE(parseError("redc:move=x,0@t=1").find("'x' is not a number"), std::string::npos);
  EXPECT_NE(parseError("redc:move=0.05,0:0@t=1").find("(0, 5] s"), std::string::npos);
  EXPECT_NE(parseError("redc:move=0.05,0@action=0").find("whole number from 1"), std::string::npos);
  EXPECT_NE(parseError("redc:move=0.05,0@action=1.5").find("whole number from 1"), std::string::npos);
  EXPECT_NE(parseError("redc:move=0.05,0@soon").find("action=N"), std::string::npos);
  EXPECT_NE(parseError("redc:move=0.05,0").find("missing '@TRIGGER'"), std::string::npos);
}

// A pouring state in which the bottle and both cups stand free (no cup over the bottle or in
// another), realised and at rest, with the robot at its rest posture far above.
struct FreeStanding {
  FreeStanding() : world(pouringScene().model()), robot(pouringScene().model()) {
    const auto& states = pouringScene().spec().initial_states;
    for (std::uint64_t seed = 0;; ++seed) {
      const auto& st = statespace::draw_state(states, seed);
      if (!st.contains("(in redc bottle)") && !st.contains("(in whitec bottle)") && !st.contains("(in redc whitec)") &&
          !st.contains("(in whitec redc)")) {
        (void)sim::ScenarioRealiser(pouringScene()).realise(world, st, seed);
        break;
      }
    }
  }
  // slides `object` 4 cm towards the middle of the table part it stands on (so it stays on it)
  // and turns it by `degrees`; returns the schedule's account
  std::string slide(const std::string& object, double degrees) {
    const int b = pouringScene().objectBody(object);
    start = world.bodyPose(b);
    Eigen::Vector2d middle(1e9, 1e9);
    for (const char* part : {"tablel", "tablem", "tabler"}) {
      const Eigen::Vector2d c = world.bodyPose(pouringScene().partBody(part)).position.head<2>();
      if ((c - start.position.head<2>()).norm() < (middle - start.position.head<2>()).norm()) middle = c;
    }
    Eigen::Vector2d towards = middle - start.position.head<2>();
    towards = towards.norm() > 1e-6 ? Eigen::Vector2d(towards.normalized()) : Eigen::Vector2d(1.0, 0.0);
    asked = 0.04 * towards;
    sim::Perturbation p = sim::parse_perturbation(object + ":move=0,0," + std::to_string(degrees) + "@t=0");
    p.move->shift = asked;
    return disturb(p, b);
  }
  // knocks `object`'s top by `metres` along x; returns the schedule's account
  std::string knock(const std::string& object, double metres) {
    const int b = pouringScene().objectBody(object);
    start = world.bodyPose(b);
    return disturb(sim::parse_perturbation(object + ":knock=" + std::to_string(metres) + ",0@t=0"), b);
  }
  // runs `p` on body `b` for 1.5 s, the hand far above; the schedule's account
  std::string disturb(const sim::Perturbation& p, int b) {
    sim::PerturbationSchedule schedule({p}, {b}, world.time());
    robot.setObserver([&](const sim::World&) { schedule.update(world, Eigen::Vector3d(0, 0, 5), false, [] { return -1; }); });
    robot.wait(world, 1.5);
    robot.setObserver({});
    end = world.bodyPose(b);
    std::string events;
    for (const auto& e : schedule.fired()) events += e + "\n";
    return events;
  }
  sim::World world;
  sim::Robot robot;
  Pose start, end;
  Eigen::Vector2d asked = Eigen::Vector2d::Zero();
};

TEST(Perturbation, ACupSlidAlongTheTableArrivesWhereItWasLedUprightAndTurned) {
  FreeStanding scene;
  const std::string events = scene.slide("whitec", 20.0);
  const Eigen::Vector2d moved = (scene.end.position - scene.start.position).head<2>();
  // friction leaves it a few millimetres behind the path, never off it
  EXPECT_LT((moved - scene.asked).norm(), 0.006) << events;
  EXPECT_LT(tiltDegrees(scene.end), 3.0) << events;
  EXPECT_NEAR(std::remainder(yawOf(scene.end) - yawOf(scene.start), 2.0 * std::numbers::pi) * 180.0 / std::numbers::pi, 20.0, 3.0)
      << events;
  EXPECT_NE(events.find("sliding whitec"), std::string::npos) << events;
  EXPECT_NE(events.find("whitec moved"), std::string::npos) << events;
  EXPECT_NE(events.find("(asked 40.0 mm)"), std::string::npos) << events;
  // and it has stopped there
  const int b = pouringScene().objectBody("whitec");
  EXPECT_LT(scene.world.bodyVelocity(b).linear.norm(), 0.01);
}

// A knock leads the cup's rim and lets go: a little and the cup rocks back onto its bottom, far
// enough past its tipping point and it falls over; the physics decides which.
TEST(Perturbation, ACupKnockedALittleRocksBackAndKnockedFarFallsOver) {
  {
    FreeStanding scene;
    const std::string events = scene.knock("redc", 0.02);
    EXPECT_LT(tiltDegrees(scene.end), 5.0) << events;
    EXPECT_LT((scene.end.position - scene.start.position).head<2>().norm(), 0.01) << events;
    EXPECT_NE(events.find("knocking redc's top by (0.02, 0) m over 0.3 s"), std::string::npos) << events;
    EXPECT_NE(events.find("tilted 0 deg"), std::string::npos) << events;
  }
  {
    FreeStanding scene;
    const std::string events = scene.knock("redc", 0.08);
    EXPECT_GT(tiltDegrees(scene.end), 60.0) << events;
    EXPECT_NE(events.find("redc moved"), std::string::npos) << events;
  }
  EXPECT_NE(parseError("redc:knock=0.05@t=0").find("knock=DX,DY"), std::string::npos);
  EXPECT_NE(parseError("redc:knock=0.4,0@t=0").find("at most 0.3 m"), std::string::npos);
  const sim::Perturbation k = sim::parse_perturbation("redc:knock=0.05,0.01@near=0.2");
  EXPECT_TRUE(k.at_the_top);
  EXPECT_DOUBLE_EQ(k.duration, 0.3);
}

// A slide is along the table: a cup over the bottle's mouth waits for the table (a hand would
// lift it, not drive it into the neck), and fires on it at once where no table is given.
TEST(Perturbation, ACupOverTheBottleIsNotSlidAlongTheTable) {
  const auto& states = pouringScene().spec().initial_states;
  for (const bool with_table : {true, false}) {
    sim::World world(pouringScene().model());
    sim::Robot robot(pouringScene().model());
    for (std::uint64_t seed = 0;; ++seed)
      if (statespace::draw_state(states, seed).contains("(in redc bottle)")) {
        (void)sim::ScenarioRealiser(pouringScene()).realise(world, statespace::draw_state(states, seed), seed);
        break;
      }
    double top = -1e9;
    for (const auto& part : pouringScene().spec().table_parts)
      top = std::max(top, world.worldBoundingBox(pouringScene().partBody(part)).max().z());
    const int cup = pouringScene().objectBody("redc");
    sim::PerturbationSchedule schedule({sim::parse_perturbation("redc:move=0.03,0@t=0")}, {cup}, world.time(),
                                       with_table ? std::optional<double>(top) : std::nullopt);
    robot.setObserver([&](const sim::World&) { schedule.update(world, Eigen::Vector3d(0, 0, 5), false, [] { return -1; }); });
    robot.wait(world, 0.2);
    robot.setObserver({});
    EXPECT_EQ(schedule.hasFired(0), !with_table);
  }
}

TEST(Perturbation, TheBottleSlidWithItsWaterKeepsEveryBeadAndStaysUpright) {
  FreeStanding scene;
  const int inside = pouringScene().water().countInside(scene.world, "bottle");
  ASSERT_GT(inside, 0);
  const std::string events = scene.slide("bottle", 0.0);
  const Eigen::Vector2d moved = (scene.end.position - scene.start.position).head<2>();
  EXPECT_LT((moved - scene.asked).norm(), 0.008) << events;
  EXPECT_LT(tiltDegrees(scene.end), 3.0) << events;
  EXPECT_EQ(pouringScene().water().countInside(scene.world, "bottle"), inside) << events;
}

TEST(Perturbation, TheSameDisplacementGivesTheSamePosesToTheBit) {
  FreeStanding a;
  FreeStanding b;
  EXPECT_EQ(a.slide("redc", -15.0), b.slide("redc", -15.0));
  EXPECT_EQ(a.end.position, b.end.position);
  EXPECT_EQ(a.end.orientation.coeffs(), b.end.orientation.coeffs());
}

// Paper Fig. 9 in the stacking scene: the box the first stored pick goes for is slid along the
// table as the hand enters the 0.19 m around it, with the teacher switched off.
struct SlidDuringTheApproach {
  SlidDuringTheApproach() : path(test::scratch_path("slid.sqlite").string()) {
    std::filesystem::remove(path);
    schemadb::OpenOptions o;
    o.sync_to_disk = false;
    schemadb::SchemaDatabase db(path, o);
    sim::TeachingOracle teacher(stacking(), 1);
    sim::ExecutionLoop loop(stacking(), db, &teacher);
    EXPECT_TRUE(loop.solve(1).solved);
  }
  execution::ProblemReport replay(const std::string& move) const { return disturbed("greenb:move=" + move + "@near=0.19"); }
  execution::ProblemReport disturbed(const std::string& spec,
                                     sim::TargetFollowing follow = sim::TargetFollowing::SegmentStart) const {
    schemadb::OpenOptions o;
    o.sync_to_disk = false;
    schemadb::SchemaDatabase db(path, o);
    sim::LoopConfig config;
    config.player.follow_target = follow;
    sim::ExecutionLoop loop(stacking(), db, nullptr, config);
    return loop.solve(1, {sim::parse_perturbation(spec)});
  }
  static const sim::TaskScene& stacking() {
    static const sim::TaskScene scene(scenario::load_task_scenario("stacking", OCTAMP_SOURCE_DIR));
    return scene;
  }
  std::string path;
};

TEST(Perturbation, ABoxSlidThreeCentimetresAsTheHandComesIsTakenWhereItStandsWithoutAReplan) {
  const SlidDuringTheApproach cell;
  const execution::ProblemReport r = cell.replay("0,0.03");
  EXPECT_TRUE(r.solved) << execution::to_json(r);
  EXPECT_EQ(r.replans, 0) << execution::to_json(r);
  EXPECT_EQ(r.failures, 0) << execution::to_json(r);
  EXPECT_EQ(r.demonstrations, 0);
  ASSERT_EQ(r.events.size(), 2u) << execution::to_json(r);
  EXPECT_NE(r.events[0].find("sliding greenb by (0, 0.03) m"), std::string::npos) << r.events[0];
  const double mm = std::stod(r.events[1].substr(r.events[1].find("moved") + 6));
  EXPECT_NEAR(mm, 30.0, 5.0) << r.events[1];
}

TEST(Perturbation, ABoxSlidEightCentimetresFailsThePickOnItsFingersAndIsReplannedFromWhereItIs) {
  const SlidDuringTheApproach cell;
  const execution::ProblemReport r = cell.replay("0,0.08");
  ASSERT_FALSE(r.actions.empty());
  // the stored pick's adaptation does not reach that far: the fingers come down on the box
  EXPECT_FALSE(r.actions.front().ok) << execution::to_json(r);
  EXPECT_NE(r.actions.front().cause.find("the robot struck greenb"), std::string::npos) << r.actions.front().cause;
  EXPECT_GE(r.replans, 1);
  EXPECT_TRUE(r.solved) << execution::to_json(r);
  EXPECT_EQ(r.demonstrations, 0);
  ASSERT_EQ(r.events.size(), 2u) << execution::to_json(r);
  const double mm = std::stod(r.events[1].substr(r.events[1].find("moved") + 6));
  EXPECT_NEAR(mm, 80.0, 8.0) << r.events[1];
}

// Fig. 9's adaptation: the disturbance comes while the hand is in the pick's last segment, so a
// motion that reads its target only as a segment starts comes down where the box was; one that
// carries its running segment along with the box picks it where it now stands.
TEST(Perturbation, ABoxSlidFiveCentimetresIsPickedByAMotionThatFollowsItAndMissedByOneThatDoesNot) {
  const SlidDuringTheApproach cell;
  const std::string spec = "greenb:move=0,0.05@near=0.19";
  const execution::ProblemReport followed = cell.disturbed(spec, sim::TargetFollowing::Continuous);
  EXPECT_TRUE(followed.solved) << execution::to_json(followed);
  EXPECT_EQ(followed.failures, 0) << execution::to_json(followed);
  EXPECT_EQ(followed.replans, 0);
  ASSERT_EQ(followed.disturbances.size(), 1u);
  EXPECT_TRUE(followed.disturbances[0].happened);
  EXPECT_NEAR(followed.disturbances[0].moved_m, 0.05, 0.005);

  const execution::ProblemReport unfollowed = cell.disturbed(spec, sim::TargetFollowing::SegmentStart);
  ASSERT_FALSE(unfollowed.actions.empty());
  EXPECT_FALSE(unfollowed.actions.front().ok) << execution::to_json(unfollowed);
  EXPECT_GE(unfollowed.replans, 1);
  // the same slide, physically: the motions differ only after it
  EXPECT_NEAR(unfollowed.disturbances[0].moved_m, followed.disturbances[0].moved_m, 1e-3);
}

TEST(Perturbation, AReplayOnlyTriggerWaitsThroughTheTeachersDemonstrationsAndFiresInAReplay) {
  const std::string spec = "greenb:move=0,0.03@replay,near=0.19";
  EXPECT_TRUE(sim::parse_perturbation(spec).during_replay_only);
  EXPECT_FALSE(sim::parse_perturbation("greenb:move=0,0.03@near=0.19").during_replay_only);
  EXPECT_NE(parseError("greenb:move=0,0.03@replay,soon").find("unknown trigger 'soon'"), std::string::npos);
  // from an empty database every action is the teacher's: the hand comes near greenb, no slide
  schemadb::OpenOptions o;
  o.sync_to_disk = false;
  schemadb::SchemaDatabase db(":memory:", o);
  sim::TeachingOracle teacher(SlidDuringTheApproach::stacking(), 1);
  sim::ExecutionLoop loop(SlidDuringTheApproach::stacking(), db, &teacher);
  const execution::ProblemReport taught = loop.solve(1, {sim::parse_perturbation(spec)});
  EXPECT_TRUE(taught.solved);
  ASSERT_EQ(taught.disturbances.size(), 1u);
  EXPECT_FALSE(taught.disturbances[0].happened) << execution::to_json(taught);
  EXPECT_TRUE(taught.events.empty());
  // the same problem replayed from what it stored: it fires
  const execution::ProblemReport replayed = loop.solve(1, {sim::parse_perturbation(spec)});
  EXPECT_EQ(replayed.demonstrations, 0);
  EXPECT_TRUE(replayed.disturbances[0].happened) << execution::to_json(replayed);
  EXPECT_EQ(replayed.disturbances[0].spec, spec);
}

TEST(Perturbation, ADisturbanceIsDrawnFromTheProblemsSeedAloneAndScalesWithTheSize) {
  const scenario::ScenarioSpec& spec = SlidDuringTheApproach::stacking().spec();
  sim::DisturbanceConfig config;
  config.probability = 1.0;
  std::set<std::string> objects;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    config.size = 0.05;
    const auto a = sim::draw_disturbance(spec, config, seed);
    ASSERT_TRUE(a.has_value());
    EXPECT_EQ(sim::draw_disturbance(spec, config, seed)->text, a->text);  // the seed alone decides
    ASSERT_TRUE(a->move.has_value());
    EXPECT_NEAR(a->move->shift.norm(), 0.05, 1e-4) << a->text;
    EXPECT_TRUE(a->near.has_value());
    EXPECT_TRUE(a->during_replay_only);
    objects.insert(a->object);
    // the recorded text is what runs
    const sim::Perturbation again = sim::parse_perturbation(a->text);
    EXPECT_EQ(again.move->shift, a->move->shift);
    EXPECT_EQ(again.object, a->object);
    // a larger slide of the same problem: the same object, the same direction
    config.size = 0.10;
    const auto b = sim::draw_disturbance(spec, config, seed);
    ASSERT_TRUE(b.has_value());
    EXPECT_EQ(b->object, a->object);
    EXPECT_NEAR(b->move->shift.normalized().dot(a->move->shift.normalized()), 1.0, 1e-3) << a->text << " / " << b->text;
  }
  EXPECT_EQ(objects.size(), spec.objects.size()) << "40 seeds draw every object";
  config.probability = 0.0;
  for (std::uint64_t seed = 0; seed < 10; ++seed) EXPECT_FALSE(sim::draw_disturbance(spec, config, seed).has_value());
  // about half the problems at probability 0.5, and each of them disturbed as at probability 1
  config.probability = 0.5;
  config.size = 0.05;
  int drawn = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed)
    if (const auto d = sim::draw_disturbance(spec, config, seed)) {
      ++drawn;
      sim::DisturbanceConfig always = config;
      always.probability = 1.0;
      EXPECT_EQ(d->text, sim::draw_disturbance(spec, always, seed)->text);
    }
  EXPECT_GT(drawn, 70);
  EXPECT_LT(drawn, 130);
  // a knock of the same problem: the same object and direction, its top led instead
  config.probability = 1.0;
  sim::DisturbanceConfig knock = config;
  knock.kind = sim::DisturbanceKind::Knock;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const auto slide = sim::draw_disturbance(spec, config, seed);
    const auto k = sim::draw_disturbance(spec, knock, seed);
    ASSERT_TRUE(k.has_value());
    EXPECT_TRUE(k->at_the_top) << k->text;
    EXPECT_NE(k->text.find(":knock="), std::string::npos) << k->text;
    EXPECT_DOUBLE_EQ(k->duration, 0.3);
    EXPECT_EQ(k->object, slide->object);
    EXPECT_EQ(k->move->shift, slide->move->shift);
  }
}

TEST(Perturbation, ADisplacementStillUnderWayWhenTheProblemEndsIsMeasured) {
  const SlidDuringTheApproach cell;
  const double end = cell.disturbed("whiteb:0,0,0@t=1000").sim_seconds;  // fires never: the undisturbed replay
  // a slow slide of the tower's bottom box that starts 1 s before the problem ends (0.4 s
  // before its last action does) and lasts 2 s: the problem waits for it to be measured
  char spec[80];
  std::snprintf(spec, sizeof spec, "whiteb:move=0.005,0:2@t=%.3f", end - 1.0);
  const execution::ProblemReport r = cell.disturbed(spec);
  ASSERT_EQ(r.events.size(), 2u) << execution::to_json(r);
  EXPECT_NE(r.events[0].find("sliding whiteb"), std::string::npos) << r.events[0];
  EXPECT_NE(r.events[1].find("whiteb moved"), std::string::npos) << r.events[1];
}

TEST(Perturbation, TheSameDisturbedProblemGivesTheSameReport) {
  const SlidDuringTheApproach cell;
  execution::ProblemReport a = cell.replay("0,0.05,10");
  execution::ProblemReport b = cell.replay("0,0.05,10");
  a.wall_seconds = b.wall_seconds = 0.0;
  a.plan_ms = b.plan_ms = 0.0;
  for (auto* r : {&a, &b})
    for (auto& act : r->actions) {
      act.wall_seconds = 0.0;
      act.timings = {};
    }
  for (auto* r : {&a, &b})
    for (auto& pl : r->plans) pl.milliseconds = 0.0;
  EXPECT_EQ(execution::to_json(a), execution::to_json(b));
  EXPECT_EQ(a.events, b.events);
}

}  // namespace
