// `octamp run` / `compare` / `timing` / `plot` as a user runs them: identical tables whatever
// --jobs is, a kill -9 in the middle then --resume gives the tables of an uninterrupted batch,
// figures written, bad arguments refused with nothing touched.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <thread>

#include "experiments/batch/csv_table.hpp"
#include "core/schemadb/schema_database.hpp"
#include "tests/sim/batch_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using octamp::test::bytes;
using octamp::test::expect_same_tables;
using octamp::test::fresh;
using octamp::test::ProcessResult;
using octamp::test::rows_in;

ProcessResult run(const std::string& args) { return octamp::test::run_octamp(args); }

// Starts `octamp ARGS` in a process group of its own and kills the group (parent and children)
// with SIGKILL once run 0 in `dir` has finished two problems; returns when the whole group is
// gone, so the folder is free for a resume.
void killAfterTwoProblems(const std::string& args, const fs::path& dir) {
  const pid_t pid = octamp::test::start_octamp_group("exec " + std::string(OCTAMP_BINARY) + " " + args);
  ASSERT_GT(pid, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (rows_in(dir / "runs/run_000/problems.csv") < 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_EQ(kill(-pid, SIGKILL), 0);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the batch finished before it could be killed";
  for (int waited = 0; kill(-pid, 0) == 0 && waited < 1000; ++waited) std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

}  // namespace

TEST(CliBatch, TablesAreTheSameWithOneOrTwoJobs) {
  const fs::path one = fresh("jobs1"), two = fresh("jobs2");
  const ProcessResult a = run("run --task stacking --runs 2 --problems 3 --seed 5 --jobs 1 --out " + one.string());
  ASSERT_EQ(a.code, 0) << a.out;
  const ProcessResult b = run("run --task stacking --runs 2 --problems 3 --seed 5 --jobs 2 --out " + two.string());
  ASSERT_EQ(b.code, 0) << b.out;
  expect_same_tables(one, two);
  EXPECT_NE(a.out.find("stacking (ac), 2 runs × 3 problems: 6/6 solved"), std::string::npos) << a.out;
  EXPECT_EQ(rows_in(one / "problems.csv"), 6);
  // figures from matplotlib, non-empty PNGs
  for (const char* f : {"fig3_acs.png", "fig4_demo_ratio.png"}) {
    ASSERT_TRUE(fs::exists(one / f)) << a.out;
    EXPECT_GT(fs::file_size(one / f), 1000u);
    EXPECT_EQ(bytes(one / f).substr(1, 3), "PNG");
  }
  const std::string summary = bytes(one / "summary.json");
  for (const char* field : {"\"task\": \"stacking\"", "\"runs\": 2", "\"seed\": 5", "\"octamp\": \"0.", "\"per_problem\": [",
                            "\"acs_mean\": "})
    EXPECT_NE(summary.find(field), std::string::npos) << field << " in " << summary;

  // plot redraws without rerunning; timing writes Fig. 7 and the grounding table
  fs::remove(one / "fig3_acs.png");
  const ProcessResult p = run("plot " + one.string());
  EXPECT_EQ(p.code, 0) << p.out;
  EXPECT_TRUE(fs::exists(one / "fig3_acs.png")) << p.out;
  // no Python with matplotlib: a clear message, the tables untouched, success
  fs::remove(one / "fig3_acs.png");
  const std::string table = bytes(one / "problems.csv");
  const ProcessResult none = octamp::test::run_command("OCTAMP_PYTHON=/bin/false " + std::string(OCTAMP_BINARY) + " plot " + one.string());
  EXPECT_EQ(none.code, 0) << none.out;
  EXPECT_NE(none.out.find("no figures: no Python with matplotlib found"), std::string::npos) << none.out;
  EXPECT_FALSE(fs::exists(one / "fig3_acs.png"));
  EXPECT_EQ(bytes(one / "problems.csv"), table);
  const ProcessResult t = run("timing " + one.string() + " " + two.string());
  EXPECT_EQ(t.code, 0) << t.out;
  EXPECT_NE(t.out.find("| stacking | 10 |"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("| paper (Sec. IV) | | 5.7 | 10 | 10.6 |"), std::string::npos) << t.out;
  EXPECT_GT(fs::file_size(one / "fig7_planning.png"), 1000u);
}

TEST(CliBatch, AKillInTheMiddleThenResumeGivesTheUninterruptedTables) {
  const fs::path whole = fresh("whole"), killed = fresh("killed");
  const std::string args = "run --task stacking --runs 2 --problems 4 --seed 11 --jobs 2 --out ";
  ASSERT_EQ(run(args + whole.string()).code, 0);
  killAfterTwoProblems(args + killed.string(), killed);
  if (HasFatalFailure()) return;
  EXPECT_FALSE(fs::exists(killed / "problems.csv")) << "a killed batch has no merged tables";

  // without --resume the folder is refused and left as it is
  const std::string before = bytes(killed / "runs/run_000/problems.csv");
  const ProcessResult again = run(args + killed.string());
  EXPECT_EQ(again.code, 2) << again.out;
  EXPECT_NE(again.out.find("--resume continues it"), std::string::npos) << again.out;
  EXPECT_EQ(bytes(killed / "runs/run_000/problems.csv"), before);

  const ProcessResult resumed = run(args + killed.string() + " --resume");
  ASSERT_EQ(resumed.code, 0) << resumed.out;
  expect_same_tables(whole, killed);
  for (const char* r : {"run_000", "run_001"}) {
    octamp::schemadb::SchemaDatabase db((killed / "runs" / r / "schemata.sqlite").string());  // integrity checked on open
    octamp::schemadb::SchemaDatabase ref((whole / "runs" / r / "schemata.sqlite").string());
    EXPECT_EQ(db.size(), ref.size()) << r;
  }
}

TEST(CliBatch, ADisturbedBatchKilledThenResumedGivesTheUninterruptedTables) {
  const fs::path whole = fresh("disturbed-whole"), killed = fresh("disturbed-killed");
  const std::string args =
      "run --task stacking --runs 2 --problems 4 --seed 11 --jobs 2 --set disturbance.probability=1 --set disturbance.size=0.05 --out ";
  ASSERT_EQ(run(args + whole.string()).code, 0);
  const auto rows = octamp::experiments::read_csv((whole / "problems.csv").string(), true);
  int disturbed = 0;
  for (std::size_t i = 0; i < rows.rows.size(); ++i) {
    EXPECT_NE(rows.rows[i][rows.column("disturbance")].find(":move="), std::string::npos);
    if (rows.rows[i][rows.column("disturbed")] == "1") {
      ++disturbed;
      EXPECT_GT(rows.number(i, rows.column("moved_mm")), 30.0);
    }
  }
  EXPECT_GE(disturbed, 2) << "the replays of the later problems are disturbed";
  killAfterTwoProblems(args + killed.string(), killed);
  if (HasFatalFailure()) return;
  const ProcessResult resumed = run(args + killed.string() + " --resume");
  ASSERT_EQ(resumed.code, 0) << resumed.out;
  expect_same_tables(whole, killed);
}

TEST(CliBatch, DisturbRunsEveryHandlingAndSizeOnTheSameProblemsAndWritesTheTableAndFigure) {
  const fs::path out = fresh("disturb");
  // what the experiment varies is not a --set, and bad lists are refused before any folder is made
  for (const char* bad : {" --sizes 0,0.5", " --sizes 0,x", " --sizes 0.02,0.02", " --handling none,none", " --handling dodge", " --modes ac,xy",
                          " --set disturbance.size=0.1", " --set player.follow_target=continuous"}) {
    const ProcessResult r = run("disturb --problems 2 --out " + out.string() + bad);
    EXPECT_EQ(r.code, 2) << bad << ": " << r.out;
    EXPECT_FALSE(fs::exists(out)) << bad;
  }
  const ProcessResult d = run("disturb --problems 3 --sizes 0,0.05 --handling none,adapt --modes ac --out " + out.string());
  ASSERT_EQ(d.code, 0) << d.out;
  EXPECT_NE(d.out.find("held-out"), std::string::npos) << d.out;
  EXPECT_NE(d.out.find("| none | 0.0 | 0/3 |"), std::string::npos) << d.out;
  for (const char* f : {"disturbances.csv", "disturbances.md", "disturbance_causes.csv", "fig_disturbances.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f << "\n" << d.out;
  EXPECT_EQ(bytes(out / "fig_disturbances.png").substr(1, 3), "PNG");
  const auto table = octamp::experiments::read_csv((out / "disturbances.csv").string(), true);
  ASSERT_EQ(table.rows.size(), 4u);
  const auto reference = octamp::experiments::read_csv((out / "ac-none-0mm/problems.csv").string(), true);
  for (const char* batch : {"ac-none-0mm", "ac-none-50mm", "ac-adapt-0mm", "ac-adapt-50mm"}) {
    const auto p = octamp::experiments::read_csv((out / batch / "problems.csv").string(), true);
    ASSERT_EQ(p.rows.size(), 3u) << batch;
    const bool slid = std::string(batch).ends_with("50mm");
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(p.rows[i][p.column("initial_state")], reference.rows[i][reference.column("initial_state")]) << batch;
      EXPECT_EQ(p.rows[i][p.column("disturbance")].empty(), !slid) << batch;
    }
    const std::string config = bytes(out / batch / "batch.json");
    EXPECT_NE(config.find(std::string("\"set player.follow_target\": \"") +
                          (std::string(batch).find("adapt") != std::string::npos ? "continuous" : "schema_start")),
              std::string::npos)
        << config;
    EXPECT_NE(config.find("\"max_replans\": 0"), std::string::npos) << config;
  }
  // the same disturbances in both handlings: drawn from the problems' seeds alone
  const auto none = octamp::experiments::read_csv((out / "ac-none-50mm/problems.csv").string(), true);
  const auto adapt = octamp::experiments::read_csv((out / "ac-adapt-50mm/problems.csv").string(), true);
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_EQ(none.rows[i][none.column("disturbance")], adapt.rows[i][adapt.column("disturbance")]);
  // a finished experiment is not overwritten; --resume completes nothing more and rewrites the table
  EXPECT_EQ(run("disturb --problems 3 --sizes 0,0.05 --handling none,adapt --modes ac --out " + out.string()).code, 2);
  const std::string before = bytes(out / "disturbances.csv");
  const ProcessResult again = run("disturb --problems 3 --sizes 0,0.05 --handling none,adapt --modes ac --resume --out " + out.string());
  ASSERT_EQ(again.code, 0) << again.out;
  EXPECT_EQ(bytes(out / "disturbances.csv"), before);
}

TEST(CliBatch, BadArgumentsAreRefusedAndTouchNothing) {
  const fs::path out = fresh("bad");
  EXPECT_EQ(run("run --task stacking --runs 0 --out " + out.string()).code, 2);
  EXPECT_EQ(run("run --task juggling --out " + out.string()).code, 2);
  EXPECT_EQ(run("run --task stacking --seed -5 --out " + out.string()).code, 2);
  EXPECT_EQ(run("run --task stacking --problems -1 --out " + out.string()).code, 2);
  EXPECT_EQ(run("run --task stacking --jobs 0 --out " + out.string()).code, 2);
  EXPECT_FALSE(fs::exists(out)) << "a refused batch creates nothing";

  // a folder holding another batch
  ASSERT_EQ(run("run --task stacking --runs 1 --problems 1 --seed 3 --out " + out.string()).code, 0);
  const std::string problems = bytes(out / "problems.csv"), config = bytes(out / "batch.json");
  const ProcessResult other = run("run --task stacking --runs 1 --problems 2 --seed 4 --out " + out.string() + " --resume");
  EXPECT_EQ(other.code, 2) << other.out;
  EXPECT_NE(other.out.find("holds a different batch"), std::string::npos) << other.out;
  EXPECT_NE(other.out.find("\"seed\": 4"), std::string::npos) << other.out;
  EXPECT_EQ(bytes(out / "problems.csv"), problems);
  EXPECT_EQ(bytes(out / "batch.json"), config);
  // a folder of someone else's files
  const fs::path foreign = fresh("foreign");
  fs::create_directories(foreign);
  std::ofstream(foreign / "notes.txt") << "mine";
  const ProcessResult f = run("run --task stacking --out " + foreign.string());
  EXPECT_EQ(f.code, 2) << f.out;
  EXPECT_NE(f.out.find("not an octamp batch"), std::string::npos) << f.out;
  EXPECT_EQ(std::distance(fs::directory_iterator(foreign), fs::directory_iterator()), 1);
  // timing and plot of a folder that is no batch
  EXPECT_EQ(run("plot " + foreign.string()).code, 2);
  EXPECT_EQ(run("timing " + foreign.string()).code, 2);
}

TEST(CliBatch, SnapshotsOfTheFirstProblemsDoNotChangeTheNumbers) {
  const fs::path plain = fresh("plain"), shots = fresh("shots");
  ASSERT_EQ(run("run --task stacking --runs 1 --problems 2 --seed 8 --out " + plain.string()).code, 0);
  const ProcessResult s = run("run --task stacking --runs 1 --problems 2 --seed 8 --snapshots 1 --out " + shots.string());
  ASSERT_EQ(s.code, 0) << s.out;
  EXPECT_GT(fs::file_size(shots / "snapshots/problem_000.png"), 1000u);
  EXPECT_FALSE(fs::exists(shots / "snapshots/problem_001.png"));
  expect_same_tables(plain, shots);
}

TEST(CliBatch, CompareWritesTableThreeAndTheCauses) {
  const fs::path out = fresh("compare");
  // two sequences, so the spread over them is shown; a setting reaches both modes
  const ProcessResult c =
      run("compare --task stacking --runs 2 --problems 2 --seed 2 --set segmentation.radius=0.21 --out " + out.string());
  ASSERT_EQ(c.code, 0) << c.out;
  EXPECT_NE(c.out.find("SA vs AC on the same 2 sequences × 2 problems"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("| SA, octamp | 4 |"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("| 2 | 100 ± 0 % (100, 100) |"), std::string::npos) << c.out;
  for (const char* mode : {"sa", "ac"}) {
    const auto batch = octamp::experiments::read_csv((out / mode / "problems.csv").string());
    EXPECT_EQ(batch.rows.size(), 4u) << mode;
    std::ifstream config(out / mode / "batch.json");
    const std::string text((std::istreambuf_iterator<char>(config)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("segmentation.radius"), std::string::npos) << mode << ": " << text;
  }
  EXPECT_NE(c.out.find("| AC, paper | 30 | 66 | 0 | 100 % |"), std::string::npos) << c.out;
  for (const char* f : {"table3.md", "table3.csv", "causes.md", "causes.csv", "sa/problems.csv", "ac/problems.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  // both modes met the same problems
  const auto sa = octamp::experiments::read_csv((out / "sa/problems.csv").string());
  const auto ac = octamp::experiments::read_csv((out / "ac/problems.csv").string());
  ASSERT_EQ(sa.rows.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_EQ(sa.rows[i][sa.column("initial_state")], ac.rows[i][ac.column("initial_state")]);
}

TEST(CliBatch, CompareRunsEveryKeyingNamedUnderEachLoop) {
  const fs::path out = fresh("compare-modes");
  const ProcessResult c = run("compare --task stacking --problems 2 --seed 3 --modes sa,ac-operators --loop both --out " + out.string());
  ASSERT_EQ(c.code, 0) << c.out;
  EXPECT_NE(c.out.find("SA, paper's loop vs ac-operators, paper's loop vs SA vs ac-operators on the same 2 problems"),
            std::string::npos)
      << c.out;
  for (const char* row : {"| SA, paper's loop, octamp | 2 |", "| ac-operators, octamp | 2 |", "| SA, octamp | 2 |"})
    EXPECT_NE(c.out.find(row), std::string::npos) << row << "\n" << c.out;
  // the paper's loop is its three settings, recorded in the batch; octamp's loop has none of them
  const auto config_of = [&](const char* folder) {
    std::ifstream f(out / folder / "batch.json");
    return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  };
  EXPECT_NE(config_of("sa-paper-loop").find("loop.redemonstrate_failed"), std::string::npos);
  EXPECT_NE(config_of("ac-operators-paper-loop").find("\"mode\": \"ac-operators\""), std::string::npos)
      << config_of("ac-operators-paper-loop");
  EXPECT_EQ(config_of("ac-operators").find("loop.redemonstrate_failed"), std::string::npos);
  const auto causes = octamp::experiments::read_csv((out / "causes.csv").string());
  EXPECT_EQ(causes.header, (std::vector<std::string>{"cause", "sa-paper-loop", "ac-operators-paper-loop", "sa", "ac-operators"}));
  // a keying octamp does not have is a usage error, before anything runs
  const fs::path bad = fresh("compare-bad-mode");
  const ProcessResult b = run("compare --task stacking --problems 1 --modes sa,ac-window-12 --out " + bad.string());
  EXPECT_EQ(b.code, 2) << b.out;
  EXPECT_NE(b.out.find("unknown keying 'ac-window-12'"), std::string::npos) << b.out;
  EXPECT_FALSE(fs::exists(bad / "sa"));
}

TEST(CliBatch, ShardsMergedAreTheBatchRunOnOneMachine) {
  // 3 runs in 2 shards (runs 0 and 2; run 1), merged in the wrong order: the tables, per-problem
  // figures' data and batch.json of one machine's run of the same batch
  const fs::path whole = fresh("unsharded"), s0 = fresh("shard0"), s1 = fresh("shard1"), merged = fresh("merged");
  const std::string batch = "run --task stacking --runs 3 --problems 2 --seed 6 --set segmentation.radius=0.21 ";
  ASSERT_EQ(run(batch + "--out " + whole.string()).code, 0);
  const ProcessResult a = run(batch + "--shard 0/2 --out " + s0.string());
  ASSERT_EQ(a.code, 0) << a.out;
  EXPECT_NE(a.out.find("shard 0/2 of stacking (ac): runs 0, 2 done"), std::string::npos) << a.out;
  EXPECT_FALSE(fs::exists(s0 / "summary.json")) << "a shard is no batch";
  // an unfinished shard set: merging refuses and writes nothing
  const ProcessResult early = run("merge " + merged.string() + " " + s0.string());
  EXPECT_EQ(early.code, 31) << early.out;
  EXPECT_NE(early.out.find("shard 1/2 is missing"), std::string::npos) << early.out;
  EXPECT_FALSE(fs::exists(merged / "problems.csv"));
  ASSERT_EQ(run(batch + "--shard 1/2 --out " + s1.string()).code, 0);
  fs::remove_all(merged);
  const ProcessResult m = run("merge " + merged.string() + " " + s1.string() + " " + s0.string());
  ASSERT_EQ(m.code, 0) << m.out;
  EXPECT_NE(m.out.find("stacking (ac), 3 runs × 2 problems: 6/6 solved"), std::string::npos) << m.out;
  expect_same_tables(whole, merged);
  EXPECT_EQ(bytes(whole / "batch.json"), bytes(merged / "batch.json"));
  EXPECT_NE(bytes(merged / "summary.json").find("\"set segmentation.radius\": 0.21"), std::string::npos);
  EXPECT_GT(fs::file_size(merged / "fig3_acs.png"), 1000u) << m.out;
  EXPECT_TRUE(fs::exists(merged / "runs/run_002/schemata.sqlite"));

  // shards of another batch (another seed) are refused with the lines that differ
  const fs::path other = fresh("othershard"), bad = fresh("badmerge");
  ASSERT_EQ(run("run --task stacking --runs 3 --problems 2 --seed 7 --set segmentation.radius=0.21 --shard 1/2 --out " +
                other.string()).code, 0);
  const ProcessResult mixed = run("merge " + bad.string() + " " + s0.string() + " " + other.string());
  EXPECT_EQ(mixed.code, 31) << mixed.out;
  EXPECT_NE(mixed.out.find("is a shard of another batch"), std::string::npos) << mixed.out;
  EXPECT_NE(mixed.out.find("\"seed\": 7"), std::string::npos) << mixed.out;
  const ProcessResult twice = run("merge " + bad.string() + " " + s0.string() + " " + s0.string());
  EXPECT_EQ(twice.code, 31) << twice.out;
  EXPECT_NE(twice.out.find("are both shard 0/2"), std::string::npos) << twice.out;
  // a merged folder is not written over
  const ProcessResult again = run("merge " + merged.string() + " " + s0.string() + " " + s1.string());
  EXPECT_EQ(again.code, 2) << again.out;
}

TEST(CliBatch, SweepSettingsAreCheckedAndRecorded) {
  const fs::path out = fresh("sweep");
  const ProcessResult unknown = run("run --task stacking --set segmentation.radiuss=0.3 --out " + out.string());
  EXPECT_EQ(unknown.code, 2) << unknown.out;
  EXPECT_NE(unknown.out.find("unknown parameter 'segmentation.radiuss'"), std::string::npos) << unknown.out;
  const ProcessResult range = run("run --task stacking --set teacher.speed_noise=3 --out " + out.string());
  EXPECT_EQ(range.code, 2) << range.out;
  EXPECT_NE(range.out.find("out of range [0, 0.5]"), std::string::npos) << range.out;
  EXPECT_EQ(run("run --task stacking --set segmentation.radius --out " + out.string()).code, 2);
  EXPECT_EQ(run("run --task stacking --shard 2/2 --out " + out.string()).code, 2);
  EXPECT_EQ(run("run --task stacking --runs 2 --shard 0/3 --out " + out.string()).code, 2);
  EXPECT_FALSE(fs::exists(out)) << "a refused batch creates nothing";
  // a setting changes the motions: the teacher without noise demonstrates another motion, so
  // the simulated time differs from the default batch's
  const fs::path plain = fresh("sweep-default"), quiet = fresh("sweep-quiet");
  ASSERT_EQ(run("run --task stacking --runs 1 --problems 1 --seed 4 --out " + plain.string()).code, 0);
  ASSERT_EQ(run("run --task stacking --runs 1 --problems 1 --seed 4 --set teacher.position_noise=0 --set "
                "teacher.speed_noise=0 --out " + quiet.string()).code, 0);
  const std::string summary = bytes(quiet / "summary.json");
  EXPECT_NE(summary.find("\"set teacher.position_noise\": 0.0,"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"set teacher.speed_noise\": 0.0,"), std::string::npos) << summary;
  const auto sim_s = [](const fs::path& dir) {
    const auto t = octamp::experiments::read_csv((dir / "problems.csv").string());
    return t.rows.at(0).at(t.column("sim_s"));
  };
  EXPECT_NE(sim_s(plain), sim_s(quiet));
}

TEST(CliBatch, AStoredSetDownThatComesToRestOnThePartLetsGoThere) {
  // pouring batch seed 3, problem 4: the stored `place-top bottle tabler` replays the teacher's
  // set-down, whose end pose is 2 mm over contact; the replayed pick holds the bottle 2 mm
  // lower, so it stands on the part before the hand is there and the arm is held back. That
  // would be "end pose blocked" and a replan; the hand lets go once the bottle rests on the part.
  // Run with the rest posture taken only with the shoulder bent back and the frame nearest the
  // table's x axis: with the defaults problem 4 takes another plan
  const fs::path dir = fresh("set-down");
  const ProcessResult r = run("run --task pouring --runs 1 --problems 5 --seed 3 --mode ac --jobs 1 --set loop.return_to_rest=1 "
                              "--set player.demonstration_frame=0 --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto t = octamp::experiments::read_csv((dir / "actions.csv").string());
  bool found = false;
  for (const auto& row : t.rows) {
    if (row[t.column("problem")] != "4" || row[t.column("plan")] != "0" || row[t.column("step")] != "3") continue;
    found = true;
    EXPECT_EQ(row[t.column("action")], "place-top bottle tabler");
    EXPECT_EQ(row[t.column("demonstrated")], "0") << "a stored motion";
    EXPECT_EQ(row[t.column("outcome")], "ok") << row[t.column("cause")];
  }
  EXPECT_TRUE(found) << bytes(dir / "actions.csv");
}
