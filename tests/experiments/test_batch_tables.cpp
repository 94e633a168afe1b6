// The batch's tables and what is computed from them: CSV written and read back (quotes, commas,
// line ends, rows cut short by a kill), durable appends that leave no half row when the disk
// is full, problem seeds, the per-problem statistics of Figs. 3/4, Table III and its causes.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <filesystem>

#include "experiments/batch/batch_summary.hpp"
#include "experiments/batch/batch_tables.hpp"
#include "experiments/batch/sequence_sets.hpp"
#include "experiments/batch/comparison.hpp"
#include "experiments/batch/csv_table.hpp"
#include "experiments/batch/durable_file.hpp"
#include "experiments/batch/timing_tables.hpp"
#include "tests/scratch_path.hpp"

using namespace octamp;
using namespace octamp::experiments;

TEST(Csv, FieldsWithCommasQuotesAndLineEndsRoundTrip) {
  const std::vector<std::string> row{"plain", "a, b", "say \"hi\"", "two\nlines", ""};
  const std::string text = csv_row({"a", "b", "c", "d", "e"}) + csv_row(row);
  const CsvTable t = parse_csv(text, "t.csv");
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0], row);
  EXPECT_EQ(t.lines[0], 2);
}

TEST(Csv, ErrorsNameFileAndLine) {
  try {
    (void)parse_csv("a,b\n1,2\n3\n", "x.csv");
    FAIL();
  } catch (const CsvError& e) {
    EXPECT_NE(std::string(e.what()).find("x.csv:3: 1 fields, the header has 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)parse_csv("a,b\n1,2", "x.csv"), CsvError);  // cut short
  const CsvTable t = parse_csv("a,b\n1,2\n3,\"fo", "x.csv", true);
  EXPECT_EQ(t.rows.size(), 1u);
  try {
    (void)t.integer(0, t.column("a"));
    (void)parse_csv("a\nz\n", "y.csv").integer(0, 0);
    FAIL();
  } catch (const CsvError& e) {
    EXPECT_NE(std::string(e.what()).find("y.csv:2: column 'a' holds 'z', not an integer"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)t.column("nope"), CsvError);
}

TEST(DurableFile, AFullDiskLeavesNoHalfRow) {
  const std::string path = test::scratch_path("rows.csv").string();
  std::filesystem::remove(path);
  append_durably(path, "header\n");
  // a child with a 100-byte file size limit stands in for a full disk
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit limit{100, 100};
    setrlimit(RLIMIT_FSIZE, &limit);
    try {
      append_durably(path, std::string(500, 'x') + "\n");
    } catch (const FileError& e) {
      _exit(std::string(e.what()).find(path) != std::string::npos ? 7 : 8);
    }
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_EQ(WEXITSTATUS(status), 7) << "the write must fail with the file named";
  EXPECT_EQ(read_text_file(path), "header\n");
  write_atomically(path, "new\n");
  EXPECT_EQ(read_text_file(path), "new\n");
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  EXPECT_THROW(append_durably("/nonexistent-folder/x.csv", "a"), FileError);
}

TEST(BatchConfig, ProblemSeedsDependOnRunAndProblemNotOnMode) {
  EXPECT_NE(problem_seed(1, 0, 0), problem_seed(1, 0, 1));
  EXPECT_NE(problem_seed(1, 0, 0), problem_seed(1, 1, 0));
  EXPECT_NE(problem_seed(1, 0, 0), problem_seed(2, 0, 0));
  EXPECT_EQ(problem_seed(1, 3, 7), problem_seed(1, 3, 7));
  EXPECT_LT(problem_seed(99, 9, 49), 1ULL << 53);
  BatchConfig a{"stacking", 10, 50, 1, "ac", 3, "v", {}, 0, 1};
  BatchConfig b = a;
  EXPECT_EQ(config_difference(to_json(a), to_json(b)), "");
  b.seed = 2;
  EXPECT_NE(config_difference(to_json(a), to_json(b)).find("\"seed\": 2"), std::string::npos);
  EXPECT_EQ(batch_json_field(to_json(a), "task"), "stacking");
  EXPECT_EQ(batch_json_field(to_json(a), "runs"), "10");
}

TEST(BatchConfig, SettingsAndShardsRoundTripThroughBatchJson) {
  BatchConfig a{"pouring", 100, 50, 9, "sa", 2, "0.1.0 (abc)", {{"segmentation.radius", 0.25}, {"teacher.speed_noise", 0.1}}, 3, 4};
  const std::string text = to_json(a);
  EXPECT_NE(text.find("  \"set segmentation.radius\": 0.25,\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  \"shard\": \"3/4\",\n"), std::string::npos) << text;
  const BatchConfig b = read_batch_json(text, "batch.json");
  EXPECT_EQ(to_json(b), text);
  EXPECT_EQ(b.settings, a.settings);
  EXPECT_EQ(b.shard, 3);
  EXPECT_EQ(b.shards, 4);
  EXPECT_TRUE(b.runs_here(7));
  EXPECT_FALSE(b.runs_here(8));
  // the shards of one batch differ in the shard line only
  BatchConfig c = a;
  c.shard = 0;
  EXPECT_EQ(without_shard(to_json(c)), without_shard(text));
  EXPECT_EQ(without_shard(text).find("shard"), std::string::npos);
  // a plain batch's file is as before: no settings, no shard lines
  EXPECT_EQ(to_json(BatchConfig{"stacking", 10, 50, 1, "ac", 3, "v", {}, 0, 1}).find("set "), std::string::npos);
  // what this octamp did not write is refused with file and line
  std::string edited = text;
  edited.replace(edited.find("\"seed\": 9"), 9, "\"seed\": 9x");
  try {
    (void)read_batch_json(edited, "dir/batch.json");
    FAIL() << "an edited batch.json was read";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("dir/batch.json:5: not JSON"), std::string::npos) << e.what();
  }
  std::string quoted = text;
  quoted.replace(quoted.find("\"seed\": 9"), 9, "\"seed\": \"9\"");
  try {
    (void)read_batch_json(quoted, "dir/batch.json");
    FAIL() << "a seed written as a string was read";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("dir/batch.json:5: '\"9\"' is not a whole number for seed"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)read_batch_json(text + "\n", "b.json"), std::invalid_argument);
  EXPECT_THROW((void)read_batch_json("{\n  \"colour\": \"red\"\n}\n", "b.json"), std::invalid_argument);
}

// a user's scenario path may hold anything a file name can: it comes back from batch.json as it went in
TEST(BatchConfig, AScenarioPathWithQuotesAndBackslashesRoundTrips) {
  BatchConfig a{"stacking", 2, 3, 1, "ac", 3, "v", {{"loop.avoid_refused", false}, {"loop.return_to_rest", std::string("never")}}, 0, 1,
                "/data/my \"own\" scene\\v2\n.yaml"};
  const std::string text = to_json(a);
  const BatchConfig b = read_batch_json(text, "batch.json");
  EXPECT_EQ(b.scenario, a.scenario);
  EXPECT_EQ(b.settings, a.settings);
  EXPECT_EQ(batch_json_field(text, "scenario"), a.scenario);
  EXPECT_NE(text.find("  \"set loop.avoid_refused\": false,\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  \"set loop.return_to_rest\": \"never\",\n"), std::string::npos) << text;
  EXPECT_EQ(batch_json_field("not json", "task"), "");
}

TEST(BatchConfig, SettingAndShardTextsAreParsedStrictly) {
  // the value stays text until the setting's description types it (run_settings.hpp)
  EXPECT_EQ(parse_setting("segmentation.radius=0.3"), (Setting{"segmentation.radius", std::string("0.3")}));
  EXPECT_EQ(to_string(SettingValue(0.25)), "0.25");
  EXPECT_EQ(to_string(SettingValue(true)), "true");
  for (const char* bad : {"radius", "=0.3", "radius="})
    EXPECT_THROW((void)parse_setting(bad), std::invalid_argument) << bad;
  EXPECT_EQ(parse_shard("2/5"), std::make_pair(2, 5));
  for (const char* bad : {"5/5", "-1/5", "1/0", "1", "1/5x", "/5", "a/b"})
    EXPECT_THROW((void)parse_shard(bad), std::invalid_argument) << bad;
}

namespace {

ProblemRow row(int run, int problem, std::int64_t acs, int demos, int actions, int failures = 0) {
  ProblemRow r;
  r.run = run;
  r.problem = problem;
  r.acs_total = acs;
  r.demonstrations = demos;
  r.actions = actions;
  r.failures = failures;
  r.solved = failures == 0;
  return r;
}

}  // namespace

TEST(BatchSummary, MeansAndDeviationsPerProblemIndex) {
  const std::vector<ProblemRow> rows{row(0, 0, 10, 10, 10), row(1, 0, 12, 10, 10), row(0, 1, 14, 1, 10),
                                     row(1, 1, 14, 0, 10, 2), row(0, 2, 14, 0, 10), row(1, 2, 15, 1, 10)};
  const BatchSummary s = summarise(rows, 3);
  ASSERT_EQ(s.per_problem.size(), 3u);
  EXPECT_DOUBLE_EQ(s.per_problem[0].acs_mean, 11.0);
  EXPECT_NEAR(s.per_problem[0].acs_std, std::sqrt(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(s.per_problem[1].demo_ratio_mean, 0.05);
  EXPECT_EQ(s.ratio_below_10_from, 2);
  EXPECT_EQ(s.problems, 6);
  EXPECT_EQ(s.clean, 5);
  EXPECT_EQ(s.failures, 2);
  const std::string text = summary_text({"stacking", 2, 3, 1, "ac", 3, "v", {}, 0, 1}, s, 192.0, 2);
  EXPECT_NE(text.find("stacking (ac), 2 runs × 3 problems: 5/6 solved, 2 failures"), std::string::npos) << text;
  EXPECT_NE(text.find("ACs after 3 problems 14.5 ± 0.7 (paper ≈ 48 after 50)"), std::string::npos) << text;
  EXPECT_NE(text.find("demo ratio < 10 % from problem 2 (paper: after 20)"), std::string::npos) << text;
  EXPECT_NE(text.find("3 min 12 s on 2 cores"), std::string::npos) << text;
  EXPECT_NE(per_problem_csv(s).find("1,2,11.0000,1.4142,1.00000,0.00000"), std::string::npos) << per_problem_csv(s);
}

TEST(BatchSummary, AProblemWithNoActionIsLeftOutOfTheDemonstrationRatio) {
  // index 0: one run asked for 1 demonstration in 2 actions, the other executed none (diverged
  // before its first action); index 1: neither executed an action
  const std::vector<ProblemRow> rows{row(0, 0, 5, 1, 2), row(1, 0, 5, 0, 0), row(0, 1, 6, 0, 0), row(1, 1, 6, 0, 0)};
  const BatchSummary s = summarise(rows, 2);
  ASSERT_EQ(s.per_problem.size(), 2u);
  EXPECT_DOUBLE_EQ(s.per_problem[0].demo_ratio_mean, 0.5) << "the run without an action is not a ratio of 0";
  EXPECT_DOUBLE_EQ(s.per_problem[0].demo_ratio_std, 0.0);
  EXPECT_EQ(s.per_problem[0].runs, 2) << "the action contexts still count both runs";
  EXPECT_EQ(s.per_problem[1].ratio_runs, 0);
  EXPECT_EQ(s.without_actions, 3);
  EXPECT_EQ(s.ratio_below_10_from, 0) << "an index without a ratio is not one below 10 %";
  const std::string csv = per_problem_csv(s);
  EXPECT_NE(csv.find("\n1,2,5.0000,0.0000,0.50000,0.00000\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n2,2,6.0000,0.0000,,\n"), std::string::npos) << "no ratio: empty fields: " << csv;
  const std::string text = summary_text({"stacking", 2, 2, 1, "ac", 3, "v", {}, 0, 1}, s, 10.0, 1);
  EXPECT_NE(text.find("demo ratio never stays below 10 %"), std::string::npos) << text;
  EXPECT_NE(text.find(", 3 problems with no action left out of the demo ratio"), std::string::npos) << text;
  const std::string json = summary_json({"stacking", 2, 2, 1, "ac", 3, "v", {}, 0, 1}, s, 10.0, 1);
  EXPECT_NE(json.find("\"demo_ratio_mean\": null"), std::string::npos) << json;
}

TEST(BatchTables, ProblemRowsRoundTripThroughTheCsv) {
  execution::ProblemReport r;
  r.seed = 123456789;
  r.initial_state = {"(on tablel redc)", "(in hand air)"};
  r.plan_length = 4;
  r.actions.resize(5);
  r.actions[3].cause = "the robot struck redc (peak 12.5 N), then \"x\"";
  r.acs_total = 9;
  r.solved = true;
  r.end = "goal reached";
  r.plans = {{4, 0.5, true}, {2, 0.25, true}};
  const std::string text = csv_row(problems_header()) + to_csv(problem_row(2, 7, r));
  const auto rows = read_problem_rows(parse_csv(text, "p.csv"));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].run, 2);
  EXPECT_EQ(rows[0].problem, 7);
  EXPECT_EQ(rows[0].seed, 123456789u);
  EXPECT_EQ(rows[0].initial_state, "(on tablel redc) (in hand air)");
  EXPECT_EQ(rows[0].actions, 5);
  EXPECT_TRUE(rows[0].solved);
  EXPECT_EQ(rows[0].disturbance, "");
  EXPECT_FALSE(rows[0].disturbed);
  EXPECT_EQ(rows[0].moved_mm, -1.0);
  // a disturbed problem records what it was given and what the physics made of it
  execution::ProblemReport d = r;
  d.disturbances = {{"redc:move=0.05,0:0.5@replay,near=0.2", true, 0.04812}};
  const auto disturbed = read_problem_rows(parse_csv(csv_row(problems_header()) + to_csv(problem_row(2, 8, d)), "p.csv"));
  ASSERT_EQ(disturbed.size(), 1u);
  EXPECT_EQ(disturbed[0].disturbance, "redc:move=0.05,0:0.5@replay,near=0.2");
  EXPECT_TRUE(disturbed[0].disturbed);
  EXPECT_DOUBLE_EQ(disturbed[0].moved_mm, 48.1);
  // a table written before the disturbance columns reads as undisturbed
  std::vector<std::string> older(problems_header().begin(), problems_header().end() - 3);
  const std::string row_text = to_csv(problem_row(2, 7, r));
  const auto old_rows = read_problem_rows(parse_csv(csv_row(older) + row_text.substr(0, row_text.rfind(",,0,")) + "\n", "old.csv"));
  ASSERT_EQ(old_rows.size(), 1u);
  EXPECT_EQ(old_rows[0].end, "goal reached");
  EXPECT_FALSE(old_rows[0].disturbed);
  const CsvTable actions = parse_csv(csv_row(actions_header()) + action_rows(2, 7, r), "a.csv");
  EXPECT_EQ(actions.rows.size(), 5u);
  EXPECT_EQ(actions.rows[3][actions.column("cause")], r.actions[3].cause);
  const auto plans = plan_timings("pouring", parse_csv(csv_row(plans_header()) + plan_rows(2, 7, r), "pl.csv"));
  ASSERT_EQ(plans.size(), 2u);
  EXPECT_EQ(plans[1].length, 2);
}

TEST(Comparison, SeveralSequencesShowTheirSpreadNextToThePooledShare) {
  // AC over three sequences of two problems: 2, 1 and 0 problems without failure (100, 50, 0 %);
  // pooled 3/6 = 50 %, per sequence 50 ± 50 %. SA over one sequence has no spread to show.
  Comparison c;
  c.modes.push_back({"sa", summarise({row(0, 0, 3, 3, 5), row(0, 1, 3, 0, 5, 1)}, 2), {}});
  c.modes.push_back({"ac",
                     summarise({row(0, 0, 3, 3, 5), row(0, 1, 4, 1, 5), row(1, 0, 3, 3, 5, 2), row(1, 1, 4, 1, 5),
                                row(2, 0, 3, 3, 5, 1), row(2, 1, 5, 2, 6, 3)},
                               2),
                     {}});
  const BatchSummary& ac = c.modes[1].summary;
  ASSERT_EQ(ac.per_run.size(), 3u);
  EXPECT_EQ(ac.per_run[1].run, 1);
  EXPECT_EQ(ac.per_run[1].clean, 1);
  EXPECT_EQ(ac.per_run[2].failures, 4);
  EXPECT_EQ(ac.per_run[2].demonstrations, 5);
  // ACs stored: the mean over sequences after the last problem, (4 + 4 + 5) / 3
  const std::string t3 = table3_markdown(c);
  EXPECT_NE(t3.find("| AC, octamp | 6 | 13 | 6 | 50 % (3/6) | 3 | 4.3 | 3 | 50 ± 50 % (100, 50, 0) |"), std::string::npos) << t3;
  EXPECT_NE(t3.find("| SA, octamp | 2 | 3 | 1 | 50 % (1/2) | 1 | 3.0 | 1 | – |"), std::string::npos) << t3;
  const std::string csv = table3_csv(c);
  EXPECT_NE(csv.find("ac,octamp,6,13,6,3,50.0,3,3,50.0,50.0,4.3\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("sa,octamp,2,3,1,1,50.0,1,1,,,3.0\n"), std::string::npos) << csv;
  // a sequence whose physics diverged without a failure counted is not one without failure
  ProblemRow diverged = row(3, 0, 3, 3, 5);
  diverged.end = "diverged: the simulation became unstable";
  const BatchSummary d = summarise({diverged, row(3, 1, 4, 0, 5)}, 2);
  ASSERT_EQ(d.per_run.size(), 1u);
  EXPECT_EQ(d.per_run[0].run, 3);
  EXPECT_EQ(d.per_run[0].clean, 1);
  EXPECT_EQ(d.clean, 1);
}

TEST(Comparison, CausesAreCountedByWhatHappenedPhysically) {
  const FailedAction struck{"place-side whitec tablel",
                            "the robot struck redc (peak 35.1 N); redc was knocked over (tilted 80 deg) (post-condition not observed)",
                            false};
  const FailedAction struck2{"place-side whitec tablem", "the robot struck redc (peak 12 N); redc was knocked over (tilted 91 deg)",
                             false};
  const FailedAction verdict{"place-top bottle tabler", "segment sa__place-top_bottle_tabler_s1: end pose not reachable", false};
  const FailedAction teacher{"place-side whitec tablel", "teacher: lower: blocked", true};
  EXPECT_EQ(cause_category(struck), "place-side, stored motion: the robot struck redc; redc was knocked over");
  EXPECT_EQ(cause_category(struck), cause_category(struck2));
  EXPECT_EQ(cause_category(verdict), "place-top, stored motion: end pose not reachable");
  EXPECT_EQ(cause_category(teacher), "place-side, teacher: lower: blocked");
  const FailedAction facts{"place-side-inverted whitec tablel",
                           "post-condition not observed: expected (on tablel whitec); observed (on tablel air)", false};
  EXPECT_EQ(cause_category(facts), "place-side-inverted, stored motion: post-condition not observed");
  Comparison c;
  c.modes.push_back({"sa", summarise({row(0, 0, 5, 5, 10, 2), row(0, 1, 6, 1, 10)}, 2), {struck, struck2, verdict}});
  c.modes.push_back({"ac", summarise({row(0, 0, 8, 8, 10), row(0, 1, 12, 4, 10)}, 2), {teacher}});
  const std::string t3 = table3_markdown(c);
  EXPECT_NE(t3.find("| SA, octamp | 2 | 6 | 2 | 50 % (1/2) | 1 |"), std::string::npos) << t3;
  EXPECT_NE(t3.find("| AC, octamp | 2 | 12 | 0 | 100 % (2/2) | 2 |"), std::string::npos) << t3;
  EXPECT_NE(t3.find("| AC, paper | 30 | 66 | 0 | 100 % |"), std::string::npos) << t3;
  const std::string causes = causes_markdown(c);
  EXPECT_EQ(causes.find("| place-side, stored motion: the robot struck redc; redc was knocked over | 2 | 0 |"),
            causes.find("|---|---|---|\n") + 14)
      << "the most frequent cause comes first:\n" << causes;
}

TEST(Comparison, EveryKeyingHasItsRowAndItsColumnOfCauses) {
  const FailedAction struck{"place-side whitec tablel", "the robot struck redc (peak 35.1 N)", false};
  const FailedAction reach{"pour water bottle whitec", "teacher: carry over: not reachable", true};
  Comparison c;
  c.modes.push_back({"sa", summarise({row(0, 0, 2, 2, 4, 1)}, 1), {struck}});
  c.modes.push_back({"ac", summarise({row(0, 0, 4, 4, 4)}, 1), {}});
  c.modes.push_back({"ac-operators", summarise({row(0, 0, 3, 3, 4, 2)}, 1), {struck, reach}});
  const std::string t3 = table3_markdown(c);
  // octamp's rows in the order compared, then the paper's two
  const auto sa = t3.find("| SA, octamp |"), ac = t3.find("| AC, octamp |"), ops = t3.find("| ac-operators, octamp | 1 | 3 | 2 |"),
             paper = t3.find("| SA, paper |");
  ASSERT_NE(ops, std::string::npos) << t3;
  EXPECT_LT(sa, ac);
  EXPECT_LT(ac, ops);
  EXPECT_LT(ops, paper);
  EXPECT_NE(table3_csv(c).find("ac-operators,octamp,1,3,2,0,0.0,0,1,,,3.0\n"), std::string::npos) << table3_csv(c);
  const std::string causes = causes_markdown(c);
  EXPECT_EQ(causes.rfind("| cause | SA | AC | ac-operators |\n|---|---|---|---|\n", 0), 0u) << causes;
  EXPECT_NE(causes.find("| place-side, stored motion: the robot struck redc | 1 | 0 | 1 |"), std::string::npos) << causes;
  EXPECT_NE(causes.find("| pour, teacher: carry over: not reachable | 0 | 0 | 1 |"), std::string::npos) << causes;
  EXPECT_EQ(causes_csv(c).rfind("cause,sa,ac,ac-operators\n", 0), 0u) << causes_csv(c);
}

TEST(SequenceSets, TheDevelopmentAndHeldOutSeedsAreNamedAndEveryOtherSeedIsNeither) {
  using octamp::experiments::sequence_set_text;
  EXPECT_EQ(octamp::experiments::sequence_set(1), octamp::experiments::SequenceSet::Development);
  EXPECT_EQ(octamp::experiments::sequence_set(2027), octamp::experiments::SequenceSet::HeldOut);
  EXPECT_EQ(octamp::experiments::sequence_set(2), octamp::experiments::SequenceSet::Neither);
  EXPECT_EQ(sequence_set_text(1, 6).rfind("sequences: development (seed 1, runs 0-5)", 0), 0U) << sequence_set_text(1, 6);
  EXPECT_EQ(sequence_set_text(2027, 6).rfind("sequences: held-out (seed 2027, runs 0-5)", 0), 0U);
  EXPECT_EQ(sequence_set_text(2027, 6).find("neither"), std::string::npos);
  EXPECT_NE(sequence_set_text(2027, 10).find("runs 6-9 are in neither named set"), std::string::npos);
  EXPECT_NE(sequence_set_text(5, 3).find("seed 5 is neither"), std::string::npos);
}
