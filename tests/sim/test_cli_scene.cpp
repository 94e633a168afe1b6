// End to end: `octamp scene` prints a settled scene's state as a problem `octamp plan` solves;
// `octamp render` writes a PNG of the requested size; bad scenario files are bad input.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "tests/process_runner.hpp"
#include "tests/scratch_path.hpp"

namespace {

using octamp::test::ProcessResult;

ProcessResult run(const std::string& args) { return octamp::test::run_octamp(args); }

const std::string kSrc = OCTAMP_SOURCE_DIR;

}  // namespace

TEST(CliScene, PrintsTheSettledStateAsAProblemThePlannerSolves) {
  for (const std::string task : {"stacking", "pouring"}) {
    const std::string problem = octamp::test::scratch_path("scene-" + task + ".pddl").string();
    const ProcessResult s = run("scene --task " + task + " --seed 7 > " + problem);
    ASSERT_EQ(s.code, 0) << s.out;
    const ProcessResult p = run("plan --domain " + kSrc + "/scenarios/" + task + "/domain.pddl --problem " + problem);
    EXPECT_EQ(p.code, 0) << p.out;
    EXPECT_NE(p.out.find("; cost = "), std::string::npos);
  }
  const ProcessResult j = run("scene --task stacking --seed 7 --json");
  EXPECT_NE(j.out.find("\"matches\":true"), std::string::npos) << j.out;
}

TEST(CliScene, BadScenarioFilesAreBadInput) {
  const std::string bad = octamp::test::scratch_path("bad-scenario.yaml").string();
  std::ofstream(bad) << "task: stacking\nscene: models/scenes/stacking.xml\ndomain: scenarios/stacking/domain.pddl\n"
                        "goal: scenarios/stacking/goal.pddl\ntable_parts: [tablel, tablem, tabler]\n"
                        "objects:\n  - {name: whiteb, type: box, body: whiteB, colour: white}\n";
  const ProcessResult r = run("scene --scenario " + bad);
  EXPECT_EQ(r.code, 31);
  EXPECT_NE(r.out.find(bad + ":7:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("unknown key 'colour'"), std::string::npos) << r.out;
  EXPECT_EQ(run("scene --task juggling").code, 31);
}

TEST(CliStates, CountsAndDrawsTheScenariosStates) {
  const ProcessResult n = run("states --task pouring --count");
  EXPECT_EQ(n.code, 0) << n.out;
  EXPECT_EQ(n.out, "60\n");
  const ProcessResult a = run("states --task stacking --seed 4");
  const ProcessResult b = run("states --scenario " + kSrc + "/scenarios/stacking/scenario.yaml --seed 4");
  EXPECT_EQ(a.code, 0) << a.out;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out.find("(:init"), std::string::npos) << a.out;
  const std::string bad = octamp::test::scratch_path("bad-states.yaml").string();
  std::ifstream in(std::string(OCTAMP_SOURCE_DIR) + "/scenarios/stacking/scenario.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string keep = "keep: [\"(in hand air)\"]";
  text.replace(text.find(keep), keep.size(), "keep: [\"(in hand nothing)\"]");
  std::ofstream(bad) << text;
  const ProcessResult r = run("states --scenario " + bad);
  EXPECT_EQ(r.code, 31) << r.out;
  EXPECT_NE(r.out.find("'keep' names the object 'nothing'"), std::string::npos) << r.out;
  EXPECT_EQ(run("states --task stacking --scenario " + bad).code, 2);
  // a drawn state is a problem the planner solves
  const std::string prob = octamp::test::scratch_path("pouring-seed3.pddl").string();
  const ProcessResult s = run("states --task pouring --seed 3");
  ASSERT_EQ(s.code, 0);
  std::ofstream(prob) << s.out;
  const ProcessResult p = run("plan --domain " + kSrc + "/scenarios/pouring/domain.pddl --problem " + prob);
  EXPECT_EQ(p.code, 0) << p.out;
}

TEST(CliRender, WritesAPngOfTheRequestedSize) {
  const std::string png = octamp::test::scratch_path("render.png").string();
  const ProcessResult r = run("render --task stacking --seed 2 --camera top --width 320 --height 240 --no-shadows -o " + png);
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream f(png, std::ios::binary);
  std::array<unsigned char, 24> head{};
  f.read(reinterpret_cast<char*>(head.data()), head.size());
  ASSERT_TRUE(f);
  EXPECT_EQ(head[1], 'P');
  EXPECT_EQ(head[2], 'N');
  const auto be32 = [&](int at) { return (head[at] << 24) | (head[at + 1] << 16) | (head[at + 2] << 8) | head[at + 3]; };
  EXPECT_EQ(be32(16), 320);  // IHDR width
  EXPECT_EQ(be32(20), 240);  // IHDR height
  EXPECT_EQ(run("render --task stacking --camera nowhere -o " + png).code, 31);
}

TEST(CliRender, NumbersOutsideTheirRangeNaNAndInfinityAreUsageErrors) {
  const std::string png = octamp::test::scratch_path("refused.png").string();
  for (const std::string bad : {"--seed -5", "--seed 18446744073709551616", "--seed 1.5", "--lookat nan 0 0",
                                "--lookat 0 inf 0", "--lookat 0 0 1 --distance 0", "--lookat 0 0 1 --distance -1",
                                "--lookat 0 0 1 --elevation nan", "--lookat 0 0 1 --azimuth 1e309", "--width 0",
                                "--height -3"}) {
    const ProcessResult r = run("render --task stacking " + bad + " -o " + png);
    EXPECT_EQ(r.code, 2) << bad << ": " << r.out;
    EXPECT_FALSE(std::filesystem::exists(png)) << bad;
  }
  const ProcessResult unknown = run("render --task juggling -o " + png);
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.out.find("stacking"), std::string::npos) << "names the tasks that exist: " << unknown.out;
  EXPECT_NE(unknown.out.find("pouring"), std::string::npos) << unknown.out;
}

// (a frame of one colour is refused too: RenderLoading.AFrameOfOneColourIsAnErrorNotAPicture; the
// task scenes have a gradient sky, so no camera of theirs sees one colour)
TEST(CliRender, NoOsmesaIsAClearErrorAndWritesNoFile) {
  const std::string png = octamp::test::scratch_path("not-written.png").string();
  std::filesystem::remove(png);
  const ProcessResult missing =
      octamp::test::run_command("OCTAMP_OSMESA_LIBRARY=libOSMesa-absent.so.8 " + std::string(OCTAMP_BINARY) +
                                " render --task stacking -o " + png);
  EXPECT_EQ(missing.code, 7) << missing.out;
  EXPECT_NE(missing.out.find("cannot load libOSMesa-absent.so.8"), std::string::npos) << missing.out;
  EXPECT_NE(missing.out.find("apt-get install libosmesa6"), std::string::npos) << missing.out;
  EXPECT_FALSE(std::filesystem::exists(png));
}
