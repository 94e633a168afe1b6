// The execution loop end to end in MuJoCo: learning from scratch, reuse with the teacher off,
// the Fig. 4 shape over 30 problems, perturbations absorbed or forcing a replan, determinism.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "core/execution/execution_report.hpp"
#include "experiments/batch/batch_config.hpp"
#include "core/statespace/initial_states.hpp"
#include "sim/execution/execution_loop.hpp"
#include "tests/scratch_path.hpp"

namespace {

using namespace octamp;

const sim::TaskScene& stacking() {
  static const sim::TaskScene scene(scenario::load_task_scenario("stacking", OCTAMP_SOURCE_DIR));
  return scene;
}

const sim::TaskScene& pouringScene() {
  static const sim::TaskScene scene(scenario::load_task_scenario("pouring", OCTAMP_SOURCE_DIR));
  return scene;
}

// the seed whose drawn state is the paper's Table II stacking state (tablem-greenB-blueB-whiteB)
std::uint64_t table2Seed() {
  const auto states = scenario::load_task_scenario("stacking", OCTAMP_SOURCE_DIR).initial_states;
  for (std::uint64_t s = 0; s < 100000; ++s) {
    const auto& st = statespace::draw_state(states, s);
    if (st.contains("(under greenb tablem)") && st.contains("(under blueb greenb)") && st.contains("(under whiteb blueb)"))
      return s;
  }
  ADD_FAILURE() << "no seed draws the Table II state";
  return 0;
}

schemadb::SchemaDatabase scratchDb(const std::string& path) {
  std::filesystem::remove(path);
  schemadb::OpenOptions o;
  o.sync_to_disk = false;
  return schemadb::SchemaDatabase(path, o);
}

// "pre | now | post" as the report prints a context key, "-" for none
schema::ActionContextKey keyOf(const std::string& text) {
  const std::size_t a = text.find(" | "), b = text.find(" | ", a + 3);
  EXPECT_NE(b, std::string::npos) << text;
  const auto action = [](const std::string& part) {
    return part == "-" ? schema::SymbolicAction{} : schema::SymbolicAction::parse(part);
  };
  return {action(text.substr(0, a)), action(text.substr(a + 3, b - a - 3)), action(text.substr(b + 3)),
          schema::KeyKind::Context, {}, {}};
}

}  // namespace

TEST(ExecutionLoop, LearnsTableTwoThenReusesItWithTheTeacherOff) {
  const std::string path = test::scratch_path("table2.sqlite").string();
  const std::uint64_t seed = table2Seed();
  {
    auto db = scratchDb(path);
    sim::TeachingOracle teacher(stacking(), seed);
    sim::ExecutionLoop loop(stacking(), db, &teacher);
    const auto r = loop.solve(seed);
    EXPECT_TRUE(r.solved) << execution::to_json(r);
    EXPECT_EQ(r.plan_length, 12);
    EXPECT_EQ(r.failures, 0) << execution::to_json(r);
    EXPECT_GT(r.demonstrations, 0);
    EXPECT_EQ(r.new_acs, r.acs_total);
  }
  // a new database connection, no teacher: only what the file holds and the scene
  schemadb::SchemaDatabase db(path);
  const auto stored = db.size();
  sim::ExecutionLoop loop(stacking(), db, nullptr);
  const auto r = loop.solve(seed);
  EXPECT_TRUE(r.solved) << execution::to_json(r);
  EXPECT_EQ(r.demonstrations, 0);
  EXPECT_EQ(r.failures, 0) << execution::to_json(r);
  EXPECT_EQ(db.size(), stored);
  for (const auto& a : r.actions) {
    EXPECT_FALSE(a.demonstrated);
    EXPECT_GT(a.timings.trajectory_ms, 0.0);
  }
}

TEST(ExecutionLoop, AnUnknownContextWithTheTeacherOffNamesTheKey) {
  auto db = scratchDb(test::scratch_path("empty.sqlite").string());
  sim::ExecutionLoop loop(stacking(), db, nullptr);
  try {
    (void)loop.solve(3);
    FAIL() << "an empty database cannot execute a plan without a teacher";
  } catch (const sim::MissingDemonstration& e) {
    EXPECT_NE(e.key().find("pick-top box"), std::string::npos) << e.what();
  }
  EXPECT_EQ(db.size(), 0);
}

TEST(ExecutionLoop, ThirtyStackingProblemsAllSolvedWithFallingDemonstrations) {
  auto db = scratchDb(test::scratch_path("thirty.sqlite").string());
  sim::TeachingOracle teacher(stacking(), 2024);
  sim::ExecutionLoop loop(stacking(), db, &teacher);
  int first = 0, last = 0, actions_last = 0;
  for (std::uint64_t s = 1; s <= 30; ++s) {
    const auto r = loop.solve(s);
    EXPECT_TRUE(r.solved) << "seed " << s << ": " << execution::to_json(r);
    EXPECT_EQ(r.failures, 0) << "seed " << s << ": " << execution::to_json(r);
    if (s <= 10) first += r.demonstrations;
    if (s > 20) {
      last += r.demonstrations;
      actions_last += static_cast<int>(r.actions.size());
    }
  }
  // the Fig. 4 shape: most contexts are met early; late problems mostly reuse
  EXPECT_LT(last * 4, first) << "demonstrations in problems 1-10: " << first << ", 21-30: " << last;
  EXPECT_LT(last * 10, actions_last) << "demonstration ratio of problems 21-30 above 10 %";
  EXPECT_GT(db.size(), 20);
}

TEST(ExecutionLoop, ASmallPushDuringTheApproachIsAbsorbed) {
  const std::string path = test::scratch_path("push.sqlite").string();
  auto db = scratchDb(path);
  sim::TeachingOracle teacher(stacking(), 1);
  sim::ExecutionLoop loop(stacking(), db, &teacher);
  ASSERT_TRUE(loop.solve(1).solved);
  sim::ExecutionLoop replay(stacking(), db, nullptr);
  // the first pick's target, pushed sideways as the hand enters its surveillance sphere
  const auto r = replay.solve(1, {sim::parse_perturbation("greenb:0,0.92,0:0.1@near=0.19")});
  ASSERT_EQ(r.events.size(), 2u) << execution::to_json(r);
  EXPECT_TRUE(r.solved) << execution::to_json(r);
  EXPECT_EQ(r.replans, 0);
  EXPECT_EQ(r.failures, 0);
  EXPECT_NE(r.events[1].find("greenb moved"), std::string::npos);
  const double mm = std::stod(r.events[1].substr(r.events[1].find("moved") + 6));
  EXPECT_GT(mm, 20.0) << r.events[1];
}

TEST(ExecutionLoop, AHardPushFailsTheActionWithItsPhysicalCause) {
  auto db = scratchDb(test::scratch_path("shove.sqlite").string());
  sim::TeachingOracle teacher(stacking(), 1);
  sim::ExecutionLoop loop(stacking(), db, &teacher);
  ASSERT_TRUE(loop.solve(1).solved);
  const auto r = loop.solve(1, {sim::parse_perturbation("greenb:0,4,0:0.3@near=0.19")});
  ASSERT_FALSE(r.actions.empty());
  EXPECT_FALSE(r.actions.front().ok) << execution::to_json(r);
  EXPECT_NE(r.actions.front().cause.find("greenb fell off the table"), std::string::npos) << r.actions.front().cause;
  EXPECT_GE(r.failures, 1);
  EXPECT_FALSE(r.solved);  // a box on the floor is out of every plan's reach
}

TEST(ExecutionLoop, AStoredMotionThatFailedIsDemonstratedAgainTheNextTimeItsContextComes) {
  auto db = scratchDb(test::scratch_path("again.sqlite").string());
  sim::TeachingOracle teacher(stacking(), 1);
  sim::ExecutionLoop loop(stacking(), db, &teacher);
  ASSERT_TRUE(loop.solve(1).solved);
  // the first pick's replay fails: its box is shoved off the table as the hand comes near
  const auto shoved = loop.solve(1, {sim::parse_perturbation("greenb:0,4,0:0.3@near=0.19")});
  ASSERT_FALSE(shoved.actions.empty());
  ASSERT_FALSE(shoved.actions.front().demonstrated);
  ASSERT_FALSE(shoved.actions.front().ok);
  const schema::ActionContextKey key = keyOf(shoved.actions.front().key);
  EXPECT_EQ(db.find(key)->failed_replays, 1);
  // the same problem undisturbed: that context is asked for again, and only that one
  const auto again = loop.solve(1);
  EXPECT_TRUE(again.solved) << execution::to_json(again);
  ASSERT_FALSE(again.actions.empty());
  EXPECT_TRUE(again.actions.front().demonstrated);
  EXPECT_EQ(again.demonstrations, 1) << execution::to_json(again);
  EXPECT_EQ(again.new_acs, 0);
  EXPECT_EQ(db.find(key)->failed_replays, 0) << "the new demonstration replaced the schema";
  // and then it is trusted again; without a teacher a failed schema is what there is, and played
  EXPECT_EQ(loop.solve(1).demonstrations, 0);
  (void)db.count_failed_replay(key);
  const auto alone = sim::ExecutionLoop(stacking(), db, nullptr).solve(1);
  EXPECT_TRUE(alone.solved) << execution::to_json(alone);
  // the paper's loop replays it however it fared
  sim::LoopConfig paper;
  paper.redemonstrate_failed = false;
  EXPECT_EQ(sim::ExecutionLoop(stacking(), db, &teacher, paper).solve(1).demonstrations, 0);
}

TEST(ExecutionLoop, TheSameSeedsGiveTheSameReport) {
  auto once = [](const std::string& path) {
    auto db = scratchDb(path);
    sim::TeachingOracle teacher(stacking(), 5);
    sim::ExecutionLoop loop(stacking(), db, &teacher);
    std::string out = execution::to_json(loop.solve(5), execution::JsonTimings::Omit);
    out += execution::to_json(loop.solve(6), execution::JsonTimings::Omit);
    return out;
  };
  EXPECT_EQ(once(test::scratch_path("a.sqlite").string()), once(test::scratch_path("b.sqlite").string()));
}

TEST(ExecutionLoop, SingleActionKeysShareOneSchemaPerAction) {
  auto db = scratchDb(test::scratch_path("sa.sqlite").string());
  sim::TeachingOracle teacher(stacking(), 9);
  sim::LoopConfig config;
  config.mode = schema::KeyKind::SingleAction;
  sim::ExecutionLoop loop(stacking(), db, &teacher, config);
  const auto r = loop.solve(table2Seed());
  EXPECT_EQ(r.mode, "sa");
  for (const auto& a : r.actions) EXPECT_EQ(a.key.substr(0, 4), "* | ") << a.key;
  // SA keys are a_now abstracted: pick-top box {tablel, tablem, tabler, box}, place-top likewise
  EXPECT_LE(db.size(), 8);
  EXPECT_LT(r.demonstrations, r.plan_length);
}

TEST(ExecutionLoop, APouringProblemIsSolvedInThePhysicsFromAnEmptyDatabase) {
  // seed 2: a cup turned upright in the hand, the bottle poured into it, the other cup taken by
  // its bottom and put over the bottle's neck; every effect read off the settled physics
  auto db = scratchDb(test::scratch_path("pouring.sqlite").string());
  sim::TeachingOracle teacher(pouringScene(), 2);
  sim::ExecutionLoop loop(pouringScene(), db, &teacher);
  const auto r = loop.solve(2);
  EXPECT_TRUE(r.solved) << execution::to_json(r);
  EXPECT_EQ(r.failures, 0) << execution::to_json(r);
  std::string ops;
  for (const auto& a : r.actions) ops += a.action.substr(0, a.action.find(' ')) + " ";
  for (const char* op : {"pick-side-inverted ", "place-side ", "pour ", "cover "})
    EXPECT_NE(ops.find(op), std::string::npos) << op << "in " << ops;
}

namespace {

// The action of `report` that is `action`, the first time it was performed (nullptr if never).
const execution::ActionRecord* firstOf(const execution::ProblemReport& report, const std::string& action) {
  for (const auto& a : report.actions)
    if (a.action == action) return &a;
  return nullptr;
}

// Problems 0 … last of run 0 of the six pouring sequences (batch seed 1) on one database, each
// with a teacher seeded by its problem as the batch has it; the last problem's report.
std::vector<execution::ProblemReport> runZeroUpTo(int last, schema::KeyKind mode, const std::string& file) {
  auto db = scratchDb(test::scratch_path(file).string());
  sim::LoopConfig config;
  config.mode = mode;
  std::vector<execution::ProblemReport> reports;
  for (int p = 0; p <= last; ++p) {
    const std::uint64_t seed = experiments::problem_seed(1, 0, p);
    sim::TeachingOracle teacher(pouringScene(), seed);
    reports.push_back(sim::ExecutionLoop(pouringScene(), db, &teacher, config).solve(seed));
  }
  return reports;
}

// Pouring problem `seed` solved on an empty database, the teacher seeded by it.
execution::ProblemReport solveOnAFreshDatabase(std::uint64_t seed, const std::string& file) {
  auto db = scratchDb(test::scratch_path(file).string());
  sim::TeachingOracle teacher(pouringScene(), seed);
  return sim::ExecutionLoop(pouringScene(), db, &teacher).solve(seed);
}

// The first time `action` came in `report`, the teacher performed it and its effects were observed.
void expectTaughtAndDone(const execution::ProblemReport& report, const std::string& action) {
  const auto* first = firstOf(report, action);
  ASSERT_NE(first, nullptr) << execution::to_json(report, execution::JsonTimings::Omit);
  EXPECT_TRUE(first->demonstrated);
  EXPECT_TRUE(first->ok) << first->cause;
}

}  // namespace

TEST(ExecutionLoop, ACupHeldAboveTheBottlesNeckIsLetGoOfOverItsMouth) {
  // pouring seed 1696611207684608 (run 5, problem 0 of the six sequences): the teacher takes
  // the red cup by its floor end and puts it over the bottle's neck. Held with the pads' lower
  // edges 3.2 cm below the mouth, the neck (wider there than the cup is at the pads, once the cup
  // lands a few millimetres off the bottle's axis) came through the cup's wall onto both pads,
  // the thin pad of finger_r was pressed through the wall (326 N), and the opening hand dragged
  // the cup off the mouth. Held by its top 2.5 cm, the pads stay clear of the neck
  const auto r = solveOnAFreshDatabase(1696611207684608, "cover.sqlite");
  expectTaughtAndDone(r, "cover redc bottle tabler");
  EXPECT_TRUE(r.solved) << execution::to_json(r, execution::JsonTimings::Omit);
}

TEST(ExecutionLoop, ABottleThatCreptDownInTheTeachersFingersIsLetGoOfWhereItStands) {
  // pouring seed 2927809976218278 (run 3, problem 3 of the six sequences), fresh database: the
  // bottle, taken from above by its conical neck, creeps down in the fingers over the carry
  // across the stacked cups (3.5 mm over 5 s, the pads closing after it) and stands on the
  // right part 2.4 mm before the teacher's hand reaches its goal. Held back there, the arm was
  // "lower: blocked"; the teacher now feels the bottle set down and lets go, as a stored
  // set-down does
  expectTaughtAndDone(solveOnAFreshDatabase(2927809976218278, "crept.sqlite"), "place-top bottle tabler");
}

TEST(ExecutionLoop, AHandThatCannotBackOffACupItTurnedOverLiftsOffIt) {
  // pouring seed 8401920440435877 (run 5, problem 23 of the six sequences; the first two
  // actions are taught on any database): the white cup, turned upside down in the hand, is set
  // down on the left part from the far side with A7 at -2.90 rad. Backing off along the
  // approach ran A7 into its limit (-2.937) a few centimetres back, "retreat: not reachable",
  // and the plans after it failed too; the teacher now feels that and lifts the hand off
  expectTaughtAndDone(solveOnAFreshDatabase(8401920440435877, "backoff.sqlite"), "place-side-inverted whitec tablel");
}

TEST(ExecutionLoop, AHandThatCannotRiseOffACupItTurnedOverBacksOffIt) {
  // pouring seed 3990014397506509 (run 1, problem 29): the same placement from the robot's
  // side, beside the covered bottle; rising off the cup and turning down, the open hand touched
  // the bottle and the red cup over it and was "clear: not reachable". Backing off goes
  expectTaughtAndDone(solveOnAFreshDatabase(3990014397506509, "riseoff.sqlite"), "place-side-inverted whitec tablel");
}

TEST(ExecutionLoop, AnActionTheTeacherCouldNotPerformIsRefusedAndPlannedAroundLater) {
  // pouring seed 6474469273826351 (run 2, problem 26 of the six sequences; every action before
  // it is taught on any database): the teacher sets the white cup upside down on the red one on
  // the left part, and it comes to rest on it touching the red cup's wall as well, read as
  // (side whitec redc) besides the stack: a state no operator makes, from which no plan leads on.
  // The teacher saw the scene and could not do it: the next time the problem comes
  // the plan goes around that action from the start
  const std::uint64_t seed = 6474469273826351;
  auto db = scratchDb(test::scratch_path("refused.sqlite").string());
  sim::TeachingOracle teacher(pouringScene(), seed);
  sim::ExecutionLoop loop(pouringScene(), db, &teacher);
  const auto r = loop.solve(seed);
  const std::string stack = "stack-cup whitec redc tablel";
  EXPECT_FALSE(r.solved) << execution::to_json(r, execution::JsonTimings::Omit);
  EXPECT_EQ(r.failures, 1);
  EXPECT_EQ(r.refusals, 1);
  const auto* attempt = firstOf(r, stack);
  ASSERT_NE(attempt, nullptr) << execution::to_json(r, execution::JsonTimings::Omit);
  EXPECT_TRUE(attempt->demonstrated);
  EXPECT_FALSE(attempt->ok);
  EXPECT_NE(attempt->cause.find("(side whitec redc)"), std::string::npos) << attempt->cause;
  const auto refused = db.refusals();
  ASSERT_EQ(refused.size(), 1U);
  EXPECT_EQ(refused[0].action.str(), stack);
  // the same problem again on that database: planned around from the start
  const auto again = loop.solve(seed);
  EXPECT_TRUE(again.solved) << execution::to_json(again, execution::JsonTimings::Omit);
  EXPECT_EQ(again.failures, 0);
  EXPECT_EQ(again.plans.front().avoided, 1);
  EXPECT_FALSE(again.plans.front().refusals_ignored);
  EXPECT_EQ(again.refusals, 0);
  for (const auto& a : again.actions) EXPECT_NE(a.action, stack);
}

TEST(ExecutionLoop, FigureEightPairSingleActionReusesABottleMotionContextsDoNot) {
  // The first five problems of run 0 of the six pouring sequences on one database. Problem 0
  // teaches SA `place-side bottle tabler` after a pour into the white cup on the middle part,
  // and problems 1 and 2 reuse it. Problem 3 pours across the red cup on the middle part into the white
  // cup on the left, the hand turned towards the cup on the way, and then puts the
  // bottle back on the right part: SA keys motions by the action alone and replays the stored
  // put-back from there, the bottle swings into the red cup and knocks it over (the log names
  // the strike and the cup). AC keys it by its neighbours in the plan (after this pour) and
  // demonstrates anew (paper Fig. 8). Problem 4 also replays a stored cover (AC): its set-down ends 2 mm under where the
  // cup meets the mouth, and at the controller's pace the press drove finger_r's pad through
  // the cup's wall (317 N); slowed and let go on contact it holds
  const auto sa = runZeroUpTo(3, schema::KeyKind::SingleAction, "fig8-sa.sqlite");
  const std::string put_back = "place-side bottle tabler";
  const auto* reused_before = firstOf(sa[2], put_back);
  ASSERT_NE(reused_before, nullptr) << execution::to_json(sa[2], execution::JsonTimings::Omit);
  EXPECT_FALSE(reused_before->demonstrated);
  EXPECT_TRUE(reused_before->ok) << reused_before->cause;
  const execution::ActionRecord* reused_failure = nullptr;
  for (const auto& a : sa[3].actions)
    if (!a.demonstrated && !a.ok && !reused_failure) reused_failure = &a;
  ASSERT_NE(reused_failure, nullptr) << execution::to_json(sa[3]);
  EXPECT_EQ(reused_failure->action, put_back);
  EXPECT_NE(reused_failure->cause.find("redc was knocked over"), std::string::npos) << reused_failure->cause;
  // the cause names the force and what struck
  EXPECT_TRUE(std::regex_search(reused_failure->cause, std::regex(R"(the held bottle struck redc \(peak [0-9.]+ N\))")))
      << reused_failure->cause;
  EXPECT_TRUE(std::regex_search(reused_failure->cause,
                                std::regex(R"(struck [a-z]+ \(peak [0-9.]+ N, its (lwr_link[1-7]|gripper|finger_[lr])\))")))
      << reused_failure->cause;

  const auto ac = runZeroUpTo(4, schema::KeyKind::Context, "fig8-ac.sqlite");
  for (int p : {2, 3}) {
    EXPECT_TRUE(ac[p].solved) << execution::to_json(ac[p]);
    EXPECT_EQ(ac[p].failures, 0) << execution::to_json(ac[p]);
  }
  const auto* taught = firstOf(ac[3], put_back);
  ASSERT_NE(taught, nullptr) << execution::to_json(ac[3], execution::JsonTimings::Omit);
  EXPECT_TRUE(taught->demonstrated) << "after the pour across the table AC's context is new";
  EXPECT_TRUE(taught->ok) << taught->cause;
  EXPECT_TRUE(ac[4].solved) << execution::to_json(ac[4]);
  EXPECT_EQ(ac[4].failures, 0) << execution::to_json(ac[4]);
  const auto* cover = firstOf(ac[4], "cover redc bottle tabler");
  ASSERT_NE(cover, nullptr) << execution::to_json(ac[4], execution::JsonTimings::Omit);
  EXPECT_FALSE(cover->demonstrated) << "the cover was meant to be a stored motion";
  EXPECT_TRUE(cover->ok) << cover->cause;
}

// A stored turn-over (the cup taken upside down by its side and turned upright in the hand)
// says how to turn the cup held as the teacher held it. Held the other way up (the fingers
// rolled half a turn, as a pick demonstrated in another context may leave it), the stored hand
// path ends where the hand already is and the cup is set down as it was (six 30-problem pouring
// sequences: 8 problems of one run failed so). The learner then asks for a demonstration and
// keeps it in the stored one's place; PlayerConfig::turn_grasp_angle = pi plays it regardless.
TEST(ExecutionLoop, AStoredTurnOverLearnedHoldingTheCupTheOtherWayUpIsDemonstratedAnew) {
  auto db = scratchDb(test::scratch_path("regrasp.sqlite").string());
  // the arm returns to rest only with its shoulder bent back, as when this was found: returned
  // whenever off rest (the default), this problem's replays go another way, the turn-over finds
  // the cup held as the rolled record below says and is played, and nothing tests the check
  sim::LoopConfig shoulder_only;
  shoulder_only.return_to_rest = sim::Robot::RestReturn::ShoulderBentBack;
  const auto first = [&] {
    sim::TeachingOracle teacher(pouringScene(), 2);
    return sim::ExecutionLoop(pouringScene(), db, &teacher, shoulder_only).solve(2);
  }();
  ASSERT_TRUE(first.solved) << execution::to_json(first);
  // the turn-over as stored, and the same with the grasp it remembers rolled half a turn about
  // the tool axis (the cup's axis the other way round in the hand)
  std::optional<schema::ActionContextKey> turn_key;
  for (const auto& a : first.actions)
    if (a.action.rfind("place-side ", 0) == 0)
      for (const auto& k : db.keys_for_action(schema::SymbolicAction::parse(a.action)))
        if (k.str() == a.key) turn_key = k;
  ASSERT_TRUE(turn_key.has_value()) << execution::to_json(first);
  const schemadb::StoredSchema stored = *db.find(*turn_key);
  ASSERT_TRUE(stored.schema.held.has_value()) << "a turn-over starts with the cup in the hand";
  schema::Schema rolled = stored.schema;
  rolled.held->hand_T_object = Pose{Eigen::Vector3d::Zero(), Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()))}.inverse() *
                               rolled.held->hand_T_object;
  db.replace(*turn_key, rolled);

  const auto again = [&](double turn_grasp_angle) {
    sim::LoopConfig config = shoulder_only;
    config.player.turn_grasp_angle = turn_grasp_angle;
    sim::TeachingOracle teacher(pouringScene(), 2);
    return sim::ExecutionLoop(pouringScene(), db, &teacher, config).solve(2);
  };
  // played regardless: nothing is asked, whatever the physics then makes of it
  const auto regardless = again(M_PI);
  int played = 0;
  for (const auto& a : regardless.actions)
    if (a.plan == 0 && a.key == turn_key->str()) {
      EXPECT_FALSE(a.demonstrated);
      ++played;
    }
  EXPECT_EQ(played, 1) << execution::to_json(regardless);
  EXPECT_EQ(db.find(*turn_key)->schema.held, rolled.held);
  // checked: only the turn-over is demonstrated, and the demonstration takes the stored one's place
  const auto checked = again(M_PI / 2.0);
  EXPECT_TRUE(checked.solved) << execution::to_json(checked);
  for (const auto& a : checked.actions) EXPECT_EQ(a.demonstrated, a.key == turn_key->str()) << a.action;
  EXPECT_EQ(checked.demonstrations, 1);
  EXPECT_NE(db.find(*turn_key)->schema.held, rolled.held);
}
