// End to end: `octamp scene` prints a settled scene's state as a problem `octamp plan` solves;
// `octamp render` writes a PNG of the requested size; bad scenario files are bad input.
#include <gtest/gtest.h>

#include <fstream>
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
  EXPECT_NE(j.out.find("\"matches\": true"), std::string::npos) << j.out;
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
