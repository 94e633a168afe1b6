// Faults in long work: a batch killed with SIGKILL at 20 random moments always
// resumes to the tables of an uninterrupted batch with every database intact and no finished
// problem redone; a full disk stops it with a clear error and no half-written file; a second
// octamp on a folder being written is refused.
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "tests/sim/batch_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace octamp::test;

ProcessResult run(const std::string& args) { return run_octamp(args); }

std::string integrity(const fs::path& db) {
  sqlite3* h = nullptr;
  if (sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(h);
    return "cannot open";
  }
  std::string result;
  sqlite3_exec(
      h, "PRAGMA integrity_check",
      [](void* out, int, char** values, char**) {
        *static_cast<std::string*>(out) += values[0] ? values[0] : "";
        return 0;
      },
      &result, nullptr);
  sqlite3_close(h);
  return result;
}

/// The text of a table up to its last complete line: what a kill cannot have torn.
std::string complete_lines(const fs::path& csv) {
  const std::string text = bytes(csv);
  const auto end = text.rfind('\n');
  return end == std::string::npos ? "" : text.substr(0, end + 1);
}

}  // namespace

TEST(BatchFaults, TwentyKillsAtRandomMomentsThenResumeGiveTheUninterruptedTables) {
  const std::string args = "run --task stacking --runs 2 --problems 2 --seed 11 --jobs 2 --out ";
  const fs::path reference = fresh("reference");
  const auto started = std::chrono::steady_clock::now();
  ASSERT_EQ(run(args + reference.string()).code, 0);
  // the kills land within the uninterrupted batch's own duration on this machine, so a quiet
  // machine (a faster batch) does not leave most of them after its end
  const auto took = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - started);
  std::mt19937_64 rng(20261216);  // the kill moments are recorded by this seed
  std::uniform_int_distribution<int> delay_ms(30, std::max(60, static_cast<int>(took.count() * 9 / 10)));
  int finished_first = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const int delay = delay_ms(rng);
    SCOPED_TRACE("trial " + std::to_string(trial) + ": SIGKILL after " + std::to_string(delay) + " ms");
    const fs::path dir = fresh("killed" + std::to_string(trial));
    const pid_t pid = start_octamp_group("exec " + std::string(OCTAMP_BINARY) + " " + args + dir.string());
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay));
    kill(-pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFEXITED(status)) ++finished_first;
    // the batch's worker processes die with the group, but not at the same instant as its
    // leader: until the last is gone it still holds the folder, and the resume is (rightly)
    // refused as "being written by another octamp" (seen once in CI)
    for (int waited = 0; kill(-pid, 0) == 0 && waited < 1000; ++waited)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    // what the kill left complete must survive the resume byte for byte: no finished problem
    // is redone (its wall_s would differ) and nothing before it is rewritten
    std::vector<std::string> before;
    for (const char* r : {"run_000", "run_001"}) before.push_back(complete_lines(dir / "runs" / r / "problems.csv"));
    const ProcessResult resumed = run(args + dir.string() + " --resume");
    ASSERT_EQ(resumed.code, 0) << resumed.out;
    expect_same_tables(reference, dir);
    int k = 0;
    for (const char* r : {"run_000", "run_001"}) {
      const fs::path run_dir = dir / "runs" / r;
      EXPECT_EQ(bytes(run_dir / "problems.csv").rfind(before[static_cast<std::size_t>(k++)], 0), 0u) << r;
      EXPECT_EQ(integrity(run_dir / "schemata.sqlite"), "ok") << r;
      for (const auto& e : fs::directory_iterator(run_dir / "checkpoints")) {
        EXPECT_EQ(e.path().extension(), ".sqlite") << e.path() << " left behind";
        EXPECT_EQ(integrity(e.path()), "ok") << e.path();
      }
    }
    fs::remove_all(dir);
  }
  // most kills must land inside the batch, or the test shows nothing
  EXPECT_LE(finished_first, 6);
}

TEST(BatchFaults, AFullDiskStopsTheBatchWithAClearErrorAndLosesNoRow) {
  const std::string args = "run --task stacking --runs 1 --problems 3 --seed 12 --jobs 1 --out ";
  const fs::path reference = fresh("disk-reference"), dir = fresh("disk-full");
  ASSERT_EQ(run(args + reference.string()).code, 0);
  // files may not grow past 64 KiB (the database outgrows it within the three problems); the
  // signal a write past the limit raises is ignored, so the write fails with EFBIG as on a
  // full disk
  const ProcessResult full = run_command("bash -c \"ulimit -f 64; trap '' XFSZ; exec " + std::string(OCTAMP_BINARY) +
                                         " " + args + dir.string() + "\"");
  EXPECT_EQ(full.code, 7) << full.out;
  EXPECT_NE(full.out.find("every problem finished so far is stored"), std::string::npos) << full.out;
  EXPECT_NE(full.out.find("is the disk full, a file-size limit reached"), std::string::npos) << full.out;
  const int done = rows_in(dir / "runs/run_000/problems.csv");
  EXPECT_LT(done, 3) << full.out;
  // every row there is whole, and no temporary file is left
  EXPECT_EQ(complete_lines(dir / "runs/run_000/problems.csv"), bytes(dir / "runs/run_000/problems.csv"));
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_NE(e.path().extension(), ".tmp") << e.path() << " left behind";
  // with room again, --resume finishes it as if nothing happened
  const ProcessResult resumed = run(args + dir.string() + " --resume");
  ASSERT_EQ(resumed.code, 0) << resumed.out;
  expect_same_tables(reference, dir);
}

TEST(BatchFaults, ASecondOctampOnAFolderBeingWrittenIsRefused) {
  const fs::path dir = fresh("locked");
  const std::string args = "run --task stacking --runs 2 --problems 3 --seed 13 --jobs 1 --out " + dir.string();
  const pid_t first = start_octamp_group("exec " + std::string(OCTAMP_BINARY) + " " + args);
  ASSERT_GT(first, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(dir / "batch.json") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const ProcessResult second = run(args + " --resume");
  EXPECT_EQ(second.code, 8) << second.out;
  EXPECT_NE(second.out.find("is being written by another octamp (pid " + std::to_string(first) + ")"), std::string::npos)
      << second.out;
  int status = 0;
  waitpid(first, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "the first batch was disturbed";
  EXPECT_EQ(rows_in(dir / "problems.csv"), 6);
  // once it is done the folder is free again
  EXPECT_EQ(run(args + " --resume").code, 0);
}

TEST(BatchFaults, ASolveOnTheDatabaseOfARunningBatchIsRefusedAndTheBatchGoesOn) {
  const fs::path dir = fresh("db-in-use");
  // sixteen problems (~7 s): the batch must outlast the solve's start plus its 2 s busy wait even on a
  // loaded CI machine (with three it had finished by then once, and the solve got the file)
  const std::string args = "run --task stacking --runs 1 --problems 16 --seed 14 --jobs 1 --out " + dir.string();
  const fs::path db = dir / "runs/run_000/schemata.sqlite";
  const pid_t batch = start_octamp_group("exec " + std::string(OCTAMP_BINARY) + " " + args);
  ASSERT_GT(batch, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(db) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(fs::exists(db));
  // the run claims its database as it opens it; a solve arriving meanwhile would wait its 2 s
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const ProcessResult solve = run("solve --task stacking --seed 3 --db " + db.string());
  EXPECT_EQ(solve.code, 8) << solve.out;
  EXPECT_NE(solve.out.find("is in use by another process"), std::string::npos) << solve.out;
  EXPECT_NE(solve.out.find(db.string()), std::string::npos) << solve.out;
  int status = 0;
  waitpid(batch, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "the batch was disturbed";
  EXPECT_EQ(rows_in(dir / "problems.csv"), 16);
  EXPECT_EQ(integrity(db), "ok");
  // once the run is done its database is anyone's: the solve now replays stored schemata
  const ProcessResult after = run("solve --task stacking --seed 3 --db " + db.string());
  EXPECT_NE(after.code, 8) << after.out;
}

// chattr +i makes a folder unwritable even for root (permission bits do not stop root); it
// needs CAP_LINUX_IMMUTABLE, so the test skips where that is missing.
class Immutable {
 public:
  explicit Immutable(std::vector<fs::path> dirs) : dirs_(std::move(dirs)) {
    for (const auto& d : dirs_) ok_ = ok_ && run_command("chattr +i " + d.string() + " 2>/dev/null").code == 0;
  }
  ~Immutable() {
    for (const auto& d : dirs_) (void)run_command("chattr -i " + d.string() + " 2>/dev/null");
  }
  Immutable(const Immutable&) = delete;
  Immutable& operator=(const Immutable&) = delete;
  [[nodiscard]] bool ok() const { return ok_; }

 private:
  std::vector<fs::path> dirs_;
  bool ok_ = true;
};

TEST(BatchFaults, AnUnwritableRunFolderStopsTheBatchWithAClearErrorAndLosesNoRow) {
  {
    const fs::path probe = fresh("immutable-probe");
    fs::create_directories(probe);
    const Immutable check({probe});
    if (!check.ok()) GTEST_SKIP() << "chattr +i is not permitted here (needs CAP_LINUX_IMMUTABLE)";
  }
  const fs::path dir = fresh("unwritable");
  const std::string args = "run --task stacking --runs 1 --problems 4 --seed 15 --jobs 1 --out " + dir.string();
  const fs::path run_dir = dir / "runs/run_000";
  const pid_t batch = start_octamp_group("exec " + std::string(OCTAMP_BINARY) + " " + args + " 2>" +
                                         (fs::path(scratch_path("unwritable-stderr.txt"))).string());
  ASSERT_GT(batch, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (rows_in(run_dir / "problems.csv") < 1 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::string before;
  int status = 0;
  {
    // the run's folder and its checkpoints' folder become unwritable while problem 2 runs
    const Immutable frozen({run_dir, run_dir / "checkpoints"});
    ASSERT_TRUE(frozen.ok());
    before = complete_lines(run_dir / "problems.csv");
    waitpid(batch, &status, 0);
  }
  const std::string err = bytes(scratch_path("unwritable-stderr.txt"));
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 7) << err;
  EXPECT_NE(err.find("run_000"), std::string::npos) << "the message names the folder or file: " << err;
  EXPECT_NE(err.find("every problem finished so far is stored"), std::string::npos) << err;
  // nothing torn, nothing half-written, every row written before is still there
  EXPECT_EQ(complete_lines(run_dir / "problems.csv"), bytes(run_dir / "problems.csv"));
  EXPECT_EQ(bytes(run_dir / "problems.csv").substr(0, before.size()), before);
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_NE(e.path().extension(), ".tmp") << e.path() << " left behind";
  // writable again, --resume finishes the batch
  const ProcessResult resumed = run(args + " --resume");
  ASSERT_EQ(resumed.code, 0) << resumed.out;
  EXPECT_EQ(rows_in(dir / "problems.csv"), 4);
  EXPECT_EQ(bytes(run_dir / "problems.csv").substr(0, before.size()), before);
  EXPECT_EQ(integrity(run_dir / "schemata.sqlite"), "ok");
}

// A scenario of the stacking task on a scene of one's own: the task's scene as `edit` changes it,
// written in a folder of its own beside links to the model parts it includes (MuJoCo 2.2 reads
// every include relative to the main file's folder), so everything else is as in the paper's task.
fs::path write_own_scene_scenario(const fs::path& dir, const std::function<void(std::string&)>& edit) {
  const fs::path data = fs::path(OCTAMP_SOURCE_DIR);
  std::string scene = bytes(data / "models/scenes/stacking.xml");
  fs::create_directories(dir / "scenes");
  for (const char* part : {"common", "robot", "meshes", "objects"})
    fs::create_directory_symlink(data / "models" / part, dir / part);
  edit(scene);
  std::ofstream(dir / "scenes/scene.xml") << scene;
  std::string spec = bytes(data / "scenarios/stacking/scenario.yaml");
  spec.replace(spec.find("scene: models/scenes/stacking.xml"), 33, "scene: " + (dir / "scenes/scene.xml").string());
  std::ofstream(dir / "scenario.yaml") << spec;
  return dir / "scenario.yaml";
}

// A scene in which MuJoCo cannot keep up: the stacking scene plus a hinge with a spring of
// 1e9 N·m/rad, released 0.5 rad from its rest angle (explicit integration at 5 ms is stable only
// far below that stiffness).
fs::path write_diverging_scenario(const fs::path& dir) {
  return write_own_scene_scenario(dir, [](std::string& scene) {
    const std::string lamp =
        "    <body name=\"lamp\" pos=\"1.2 1.2 0.3\"><joint name=\"lamp\" type=\"hinge\" axis=\"0 0 1\" limited=\"false\" stiffness=\"1e9\" "
        "springref=\"0.5\"/><geom type=\"box\" size=\"0.02 0.02 0.02\" mass=\"0.01\"/></body>\n  </worldbody>";
    scene.replace(scene.find("  </worldbody>"), 14, lamp);
  });
}

TEST(BatchFaults, ADivergingSceneIsRecordedWithMuJoCosWarningAndTheBatchGoesOn) {
  const fs::path scenario = write_diverging_scenario(fresh("diverging-scenario"));
  const fs::path dir = fresh("diverging");
  const std::string args = "run --scenario " + scenario.string() + " --runs 2 --problems 3 --seed 16 --jobs 2 --out " +
                           dir.string();
  const fs::path cwd = fresh("diverging-cwd");
  fs::create_directories(cwd);
  const ProcessResult r = run_command("cd " + cwd.string() + " && " + std::string(OCTAMP_BINARY) + " " + args);
  ASSERT_EQ(r.code, 0) << "a diverging problem must not stop the batch: " << r.out;
  // MuJoCo's warning reaches stderr, not a MUJOCO_LOG.TXT in the user's working directory
  EXPECT_FALSE(fs::exists(cwd / "MUJOCO_LOG.TXT"));
  EXPECT_NE(r.out.find("MuJoCo warning: Nan, Inf or huge value in QACC"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("6 problems diverged"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0 problems without failure"), std::string::npos) << "a diverged problem is no clean plan: " << r.out;
  const auto t = octamp::experiments::read_csv((dir / "problems.csv").string());
  ASSERT_EQ(t.rows.size(), 6u);
  const std::size_t end = t.column("end"), solved = t.column("solved");
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    EXPECT_EQ(t.rows[i][end].rfind("diverged: ", 0), 0u) << t.rows[i][end];
    EXPECT_NE(t.rows[i][end].find("MuJoCo"), std::string::npos) << "names MuJoCo's warning: " << t.rows[i][end];
    EXPECT_NE(t.rows[i][end].find(" at t = "), std::string::npos) << t.rows[i][end];
    EXPECT_EQ(t.rows[i][solved], "0");
  }
  const std::string config = bytes(dir / "batch.json");
  EXPECT_NE(config.find("\"scenario\": \"" + scenario.string() + "\""), std::string::npos) << config;
  EXPECT_NE(config.find("\"task\": \"stacking\""), std::string::npos) << config;
  EXPECT_NE(bytes(dir / "summary.json").find("\"diverged\": 6"), std::string::npos);
  // resuming it as the task's own batch is another batch
  const ProcessResult other = run("run --task stacking --runs 2 --problems 3 --seed 16 --out " + dir.string() + " --resume");
  EXPECT_EQ(other.code, 2) << other.out;
  EXPECT_NE(other.out.find("scenario"), std::string::npos) << other.out;
  // and a --task that is not the scenario's is refused before anything is written
  const fs::path untouched = fresh("mismatch");
  const ProcessResult mismatch = run("run --task pouring --scenario " + scenario.string() + " --out " + untouched.string());
  EXPECT_EQ(mismatch.code, 2) << mismatch.out;
  // compare says so in its own name
  const ProcessResult compared = run("compare --task pouring --scenario " + scenario.string() + " --out " + untouched.string());
  EXPECT_EQ(compared.code, 2) << compared.out;
  EXPECT_NE(compared.out.find("octamp compare: --task pouring but"), std::string::npos) << compared.out;
  EXPECT_FALSE(fs::exists(untouched));
}

// MuJoCo's stack cut to 1000 numbers: enough for the scene's first computation (nothing touches
// at the model's own pose), too small once the realised objects stand on the table, so MuJoCo
// raises its error ("Stack overflow") in every problem; its default handler would end the batch.
TEST(BatchFaults, AProblemInWhichMuJoCoRaisesAnErrorIsRecordedAndTheBatchGoesOn) {
  const fs::path scenario = write_own_scene_scenario(fresh("small-stack-scenario"), [](std::string& scene) {
    const std::string size = "<size nconmax=\"200\" njmax=\"800\"/>";
    scene.replace(scene.find(size), size.size(), "<size nconmax=\"200\" njmax=\"800\" nstack=\"1000\"/>");
  });
  const fs::path dir = fresh("small-stack");
  const ProcessResult r =
      run("run --scenario " + scenario.string() + " --runs 2 --problems 2 --seed 16 --jobs 2 --out " + dir.string());
  ASSERT_EQ(r.code, 0) << "a problem MuJoCo stopped must not stop the batch: " << r.out;
  EXPECT_NE(r.out.find("4 problems diverged"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("4 problems with no action left out of the demo ratio"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir / "fig4_demo_ratio.png")) << "a curve without a ratio is drawn too: " << r.out;
  const auto t = octamp::experiments::read_csv((dir / "problems.csv").string());
  ASSERT_EQ(t.rows.size(), 4u);
  const std::size_t end = t.column("end");
  for (const auto& row : t.rows) {
    EXPECT_EQ(row[end].rfind("diverged: ", 0), 0u) << row[end];
    EXPECT_NE(row[end].find("scene.xml: MuJoCo error in "), std::string::npos) << row[end];
    EXPECT_NE(row[end].find("Stack overflow (the model's <size nstack> gives 1000 numbers)"), std::string::npos)
        << row[end];
  }
}
