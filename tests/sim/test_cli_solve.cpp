// `octamp solve` as a user runs it: learn into a database file, replay in a fresh process with
// the teacher off, JSON fields, and the exit codes of bad input, which never touch the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <algorithm>
#include <cmath>
#include <vector>
#include <regex>
#include <string>

#include "tests/process_runner.hpp"
#include "tests/scratch_path.hpp"

namespace {

using octamp::test::ProcessResult;

ProcessResult run(const std::string& args) { return octamp::test::run_octamp(args); }

/// A JSON report without its wall-clock figures, which differ between any two runs; everything
/// else must not.
std::string without_clocks(const std::string& report) {
  static const std::regex clock(R"re(,"(wall_seconds|plan_ms)":[^,}]*|,"timings_ms":\{[^}]*\})re");
  return std::regex_replace(report, clock, "");
}

std::string bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

TEST(CliSolve, LearnsIntoAFileAndReplaysInAFreshProcessWithTheTeacherOff) {
  const std::string db = octamp::test::scratch_path("solve.sqlite").string();
  std::filesystem::remove(db);
  const ProcessResult learn = run("solve --task stacking --seed 1 --db " + db + " --json");
  ASSERT_EQ(learn.code, 0) << learn.out;
  for (const char* field : {"\"solved\":true", "\"plan_length\":", "\"demonstrations\":8", "\"failures\":0",
                            "\"replans\":0", "\"acs_total\":8", "\"sim_seconds\":", "\"wall_seconds\":",
                            "\"timings_ms\":{\"query\":", "\"outcome\":\"ok\"", "\"cause\":null"})
    EXPECT_NE(learn.out.find(field), std::string::npos) << field << " in " << learn.out;
  const ProcessResult replay = run("solve --task stacking --seed 1 --db " + db + " --teacher off");
  ASSERT_EQ(replay.code, 0) << replay.out;
  EXPECT_NE(replay.out.find("0 demonstrations, 0 failures"), std::string::npos) << replay.out;
  EXPECT_EQ(replay.out.find("demonstrated"), std::string::npos) << replay.out;

  // a context the file does not hold, teacher off: its own exit code, the key named, file intact
  const std::string before = bytes(db);
  const ProcessResult miss = run("solve --task stacking --seed 3 --db " + db + " --teacher off");
  EXPECT_EQ(miss.code, 6) << miss.out;
  EXPECT_NE(miss.out.find("no schema stored for action context"), std::string::npos) << miss.out;
  EXPECT_EQ(bytes(db), before);
}

TEST(CliSolve, BadInputIsRefusedAndLeavesTheDatabaseAlone) {
  const std::string db = octamp::test::scratch_path("kept.sqlite").string();
  std::filesystem::remove(db);
  ASSERT_EQ(run("solve --task stacking --seed 2 --db " + db).code, 0);
  const std::string before = bytes(db);
  EXPECT_EQ(run("solve --task stacking --seed -5 --db " + db).code, 2);
  EXPECT_EQ(run("solve --task stacking --seed 18446744073709551616 --db " + db).code, 2);
  EXPECT_EQ(run("solve --task stacking --seed 1.5 --db " + db).code, 2);
  EXPECT_EQ(run("solve --task juggling --seed 1 --db " + db).code, 2);
  EXPECT_EQ(run("solve --task stacking --seed 1 --mode xy --db " + db).code, 2);
  EXPECT_EQ(run("solve --task stacking --seed 1 --perturb nothing@t=1 --db " + db).code, 2);
  const ProcessResult far = run("solve --task stacking --seed 1 --perturb greenb:move=0.7,0@t=1 --db " + db);
  EXPECT_EQ(far.code, 2) << far.out;
  EXPECT_NE(far.out.find("at most 0.5 m"), std::string::npos) << far.out;
  EXPECT_EQ(run("solve --task stacking --seed 1 --perturb greenb:move=0.05,0@action=0 --db " + db).code, 2);
  const ProcessResult unknown = run("solve --task stacking --seed 1 --perturb redb:0,1,0@t=1 --db " + db);
  EXPECT_EQ(unknown.code, 31) << unknown.out;
  EXPECT_NE(unknown.out.find("unknown object 'redb'"), std::string::npos) << unknown.out;
  EXPECT_EQ(bytes(db), before);

  // a file that is not a schema database: named, exit 31, not changed
  const std::string foreign = octamp::test::scratch_path("foreign.sqlite").string();
  std::ofstream(foreign) << "this is not an SQLite file, it holds someone's notes\n";
  const std::string notes = bytes(foreign);
  const ProcessResult bad = run("solve --task stacking --seed 1 --db " + foreign);
  EXPECT_EQ(bad.code, 31) << bad.out;
  EXPECT_NE(bad.out.find(foreign), std::string::npos) << bad.out;
  EXPECT_EQ(bytes(foreign), notes);
}

TEST(CliSolve, SnapshotsMakeAContactSheetWithoutChangingTheRun) {
  const std::string dir = octamp::test::scratch_path("sheet").string();
  std::filesystem::remove_all(dir);
  const ProcessResult plain = run("solve --task stacking --seed 4 --json");
  const ProcessResult shot = run("solve --task stacking --seed 4 --json --snapshots " + dir);
  ASSERT_EQ(plain.code, 0) << plain.out;
  ASSERT_EQ(shot.code, 0) << shot.out;
  EXPECT_EQ(without_clocks(plain.out), without_clocks(shot.out));
  EXPECT_GT(std::filesystem::file_size(dir + "/execution.png"), 10000u);

  // a frame sequence of the whole execution: one frame per half simulated second, the run the same
  const std::string frames = octamp::test::scratch_path("frames").string();
  std::filesystem::remove_all(frames);
  const ProcessResult seq = run("solve --task stacking --seed 4 --json --frames " + frames + " --fps 2");
  ASSERT_EQ(seq.code, 0) << seq.out;
  const std::string json = without_clocks(seq.out.substr(seq.out.find('{')));
  EXPECT_EQ(without_clocks(plain.out), json.substr(0, without_clocks(plain.out).size()));
  const auto at = plain.out.find("\"sim_seconds\":");
  ASSERT_NE(at, std::string::npos) << plain.out;
  const double sim_seconds = std::stod(plain.out.substr(at + 14));
  int pngs = 0;
  for (const auto& f : std::filesystem::directory_iterator(frames)) pngs += f.path().extension() == ".png" ? 1 : 0;
  EXPECT_NEAR(pngs, 2.0 * sim_seconds, 2.0) << sim_seconds << " s simulated";
  EXPECT_GT(std::filesystem::file_size(frames + "/frame_000000.png"), 10000u);
  EXPECT_NE(seq.out.find(std::to_string(pngs) + " frames in " + frames), std::string::npos) << seq.out;
  // ffmpeg is one of the packages scripts/setup.sh installs, so the frames always become a video
  EXPECT_GT(std::filesystem::file_size(frames + "/execution.mp4"), 1000u) << seq.out;
  // a folder holding frames already is refused (its frames would run on in the video), and
  // --fps means nothing without --frames
  const ProcessResult again = run("solve --task stacking --seed 4 --frames " + frames);
  EXPECT_EQ(again.code, 2) << again.out;
  EXPECT_NE(again.out.find("is not an empty folder"), std::string::npos) << again.out;
  EXPECT_EQ(run("solve --task stacking --seed 4 --fps 5").code, 2);
}

std::vector<std::vector<std::string>> csv_rows(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::size_t from = 0;
    for (std::size_t comma; (comma = line.find(',', from)) != std::string::npos; from = comma + 1)
      fields.push_back(line.substr(from, comma - from));
    fields.push_back(line.substr(from));
    rows.push_back(std::move(fields));
  }
  return rows;
}

TEST(CliSolve, AMotionTraceNamesTaughtAndStoredStepsWithoutChangingTheRun) {
  const std::string db = octamp::test::scratch_path("traced.sqlite").string();
  const std::string taught = octamp::test::scratch_path("taught.csv").string();
  const std::string stored = octamp::test::scratch_path("stored.csv").string();
  std::filesystem::remove(db);
  const ProcessResult plain = run("solve --task stacking --seed 4 --json");
  const ProcessResult learn = run("solve --task stacking --seed 4 --json --db " + db + " --trace " + taught + " --trace-every 10");
  ASSERT_EQ(plain.code, 0) << plain.out;
  ASSERT_EQ(learn.code, 0) << learn.out;
  const std::string json = without_clocks(learn.out.substr(learn.out.find('{')));
  EXPECT_EQ(without_clocks(plain.out), json.substr(0, without_clocks(plain.out).size()));
  const double sim_seconds = std::stod(plain.out.substr(plain.out.find("\"sim_seconds\":") + 14));

  const auto rows = csv_rows(taught);
  ASSERT_GT(rows.size(), 10u);
  EXPECT_EQ(rows[0].front(), "time");
  EXPECT_EQ(rows[0][19], "gripper_width");
  EXPECT_EQ(rows[0][26], "q7");
  // then four columns per object: where it is and how far it is tilted from upright
  ASSERT_GT(rows[0].size(), 27u);
  EXPECT_EQ((rows[0].size() - 27) % 4, 0u);
  EXPECT_EQ(rows[0].back().substr(rows[0].back().size() - 5), "_tilt");
  double carried = 0.0, tilted = 0.0;
  for (std::size_t c = 27; c + 3 < rows[0].size(); c += 4)
    for (std::size_t i = 2; i < rows.size(); ++i) {
      carried = std::max(carried, std::hypot(std::stod(rows[i][c]) - std::stod(rows[1][c]),
                                             std::stod(rows[i][c + 1]) - std::stod(rows[1][c + 1]),
                                             std::stod(rows[i][c + 2]) - std::stod(rows[1][c + 2])));
      tilted = std::max(tilted, std::stod(rows[i][c + 3]));
    }
  EXPECT_GT(carried, 0.05);  // a box was carried to its stack
  EXPECT_LT(tilted, 0.5);    // and none was knocked over
  // one row per 10 steps of 5 ms, from the realised scene's rest on (the run's sim_seconds)
  EXPECT_NEAR(static_cast<double>(rows.size() - 1), sim_seconds / 0.05, 0.05 * sim_seconds / 0.05 + 5);
  double widest = 0.0, narrowest = 1.0, far = 0.0;
  int teacher = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), rows[0].size()) << "row " << i;
    EXPECT_NE(rows[i][4], "stored") << "row " << i;  // an empty database: every action taught
    teacher += rows[i][4] == "teacher" ? 1 : 0;
    const double w = std::stod(rows[i][19]);
    widest = std::max(widest, w);
    narrowest = std::min(narrowest, w);
    const double d = std::hypot(std::stod(rows[i][5]) - std::stod(rows[i][12]), std::stod(rows[i][6]) - std::stod(rows[i][13]),
                                std::stod(rows[i][7]) - std::stod(rows[i][14]));
    far = std::max(far, d);
  }
  EXPECT_GT(teacher, static_cast<int>(rows.size()) / 2);
  EXPECT_GT(widest - narrowest, 0.02);  // the gripper opened and closed on the boxes
  EXPECT_GT(far, 0.001);                // the hand follows its target, it is not the target
  EXPECT_LT(far, 1.5);

  // the same problem replayed from the database: every action's rows say stored
  const ProcessResult replay = run("solve --task stacking --seed 4 --db " + db + " --teacher off --trace " + stored);
  ASSERT_EQ(replay.code, 0) << replay.out;
  const auto replayed = csv_rows(stored);
  ASSERT_GT(replayed.size(), 10u);
  int stored_rows = 0;
  for (std::size_t i = 1; i < replayed.size(); ++i) {
    EXPECT_NE(replayed[i][4], "teacher") << "row " << i;
    stored_rows += replayed[i][4] == "stored" ? 1 : 0;
  }
  EXPECT_GT(stored_rows, static_cast<int>(replayed.size()) / 2);

  EXPECT_EQ(run("solve --task stacking --seed 4 --trace /nonexistent/dir/trace.csv").code, 31);
  EXPECT_EQ(run("solve --task stacking --seed 4 --trace-every 5").code, 2);
}

TEST(CliSolve, AScenarioFileGivesWhatItsTaskGives) {
  const std::string own = std::string(OCTAMP_SOURCE_DIR) + "/scenarios/stacking/scenario.yaml";
  const ProcessResult by_task = run("solve --task stacking --seed 4 --json");
  const ProcessResult by_file = run("solve --scenario " + own + " --seed 4 --json");
  ASSERT_EQ(by_task.code, 0) << by_task.out;
  ASSERT_EQ(by_file.code, 0) << by_file.out;
  // the same problem, the same demonstrations, the same physics: only the clocks differ
  EXPECT_EQ(without_clocks(by_task.out), without_clocks(by_file.out));
  EXPECT_EQ(run("solve --seed 4").code, 2);
  EXPECT_EQ(run("solve --task stacking --scenario " + own + " --seed 4").code, 2);
  EXPECT_EQ(run("solve --scenario /nonexistent/scenario.yaml --seed 4").code, 31);
}

TEST(CliSolve, AScenarioWhoseDomainLacksADeclarationIsSolvedWithTheWarningOnStderr) {
  const std::string src = OCTAMP_SOURCE_DIR;
  std::string domain = bytes(src + "/scenarios/stacking/domain.pddl");
  domain.replace(domain.find(" :equality"), 10, "");
  const std::string own_domain = octamp::test::scratch_path("own-domain.pddl").string();
  std::ofstream(own_domain) << domain;
  std::string scenario = bytes(src + "/scenarios/stacking/scenario.yaml");
  const auto at = scenario.find("scenarios/stacking/domain.pddl");
  ASSERT_NE(at, std::string::npos) << scenario;
  scenario.replace(at, 30, own_domain);
  const std::string own = octamp::test::scratch_path("own-scenario.yaml").string();
  std::ofstream(own) << scenario;
  const std::string err = octamp::test::scratch_path("own-scenario.err").string();
  const ProcessResult r = octamp::test::run_command("( " + std::string(OCTAMP_BINARY) + " solve --scenario " + own +
                                                    " --seed 4 --json 2>" + err + " )");
  ASSERT_EQ(r.code, 0) << r.out << bytes(err);
  // the report is unchanged on stdout; the warning, once, on stderr
  EXPECT_EQ(without_clocks(r.out), without_clocks(run("solve --task stacking --seed 4 --json").out));
  const std::string said = bytes(err);
  EXPECT_EQ(said.rfind(own_domain + ":", 0), 0U) << said;
  EXPECT_NE(said.find("without declaring :equality"), std::string::npos) << said;
  EXPECT_EQ(said.find("warning", said.find("warning") + 1), std::string::npos) << "said more than once:\n" << said;
}

// `solve --set` builds the loop a batch builds: the settings a batch problem ran with rebuild it
// alone, and a wrong value is a usage error naming the key
TEST(CliSolve, SettingsAreTheBatchsAndAreChecked) {
  const ProcessResult bad = run("solve --task stacking --seed 4 --set loop.return_to_rest=sometimes");
  EXPECT_EQ(bad.code, 2) << bad.out;
  EXPECT_NE(bad.out.find("loop.return_to_rest=sometimes: takes one of never, shoulder_bent_back"), std::string::npos) << bad.out;
  EXPECT_EQ(run("solve --task stacking --seed 4 --set colour=red").code, 2);
  const ProcessResult plain = run("solve --task stacking --seed 4 --json");
  const ProcessResult quiet = run("solve --task stacking --seed 4 --json --set teacher.position_noise=0 --set teacher.speed_noise=0");
  ASSERT_EQ(plain.code, 0) << plain.out;
  ASSERT_EQ(quiet.code, 0) << quiet.out;
  // the teacher without its variation demonstrates other motions
  EXPECT_NE(without_clocks(plain.out), without_clocks(quiet.out));
  const ProcessResult defaults = run("solve --task stacking --seed 4 --json --set loop.avoid_refused=true --set loop.return_to_rest=always");
  ASSERT_EQ(defaults.code, 0) << defaults.out;
  EXPECT_EQ(without_clocks(plain.out), without_clocks(defaults.out)) << "the defaults set explicitly change nothing";
}
