// The disturbance experiment's tables: what a batch of disturbed problems comes to, and the
// extra simulated time against the undisturbed batch of the same mode and handling.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "experiments/batch/csv_table.hpp"
#include "experiments/batch/disturbance_tables.hpp"

namespace {

using namespace octamp::experiments;

ProblemRow problem(bool disturbed, double moved_mm, int failures, bool solved, double sim_s, int replans = 0) {
  ProblemRow r;
  r.disturbance = disturbed ? "greenb:move=0.05,0:0.5@replay,near=0.2" : "";
  r.disturbed = disturbed;
  r.moved_mm = moved_mm;
  r.failures = failures;
  r.solved = solved;
  r.sim_s = sim_s;
  r.replans = replans;
  return r;
}

}  // namespace

TEST(DisturbanceTables, ACellCountsTheDisturbedProblemsApartAndTheCausesByKind) {
  const std::vector<ProblemRow> rows{problem(true, 48.0, 0, true, 40.0), problem(true, 46.0, 1, true, 50.0, 1),
                                     problem(true, -1.0, 2, false, 20.0, 3), problem(false, -1.0, 0, true, 30.0)};
  const std::vector<FailedAction> failures{{"pick-top greenb tablem", "the robot struck greenb (peak 30.1 N, its finger_l)", false},
                                           {"pick-top greenb tablem", "the robot struck greenb (peak 12.0 N, its finger_r)", false},
                                           {"place-top greenb blueb", "greenb was knocked over (tilted 89 deg)", false}};
  const DisturbanceCell c = disturbance_cell("ac", "adapt+replan", 0.05, rows, failures);
  EXPECT_EQ(c.problems, 4);
  EXPECT_EQ(c.disturbed, 3);
  EXPECT_DOUBLE_EQ(c.moved_mm_mean, 47.0);  // the one not measured is left out
  EXPECT_EQ(c.solved, 3);
  EXPECT_EQ(c.clean, 2);
  EXPECT_EQ(c.disturbed_solved, 2);
  EXPECT_EQ(c.disturbed_clean, 1);
  EXPECT_EQ(c.failures, 3);
  EXPECT_EQ(c.replans, 4);
  EXPECT_DOUBLE_EQ(c.sim_s_mean, 35.0);
  // a diverged problem has no failure counted but is no plan without failure
  ProblemRow diverged = problem(true, 40.0, 0, false, 3.0);
  diverged.end = "diverged: SCENE: MuJoCo bad number in qacc";
  const DisturbanceCell d = disturbance_cell("ac", "none", 0.05, {diverged}, {});
  EXPECT_EQ(d.clean, 0);
  EXPECT_EQ(d.disturbed_clean, 0);
  ASSERT_EQ(c.causes.size(), 2u);
  EXPECT_EQ(c.causes[0].second, 2);  // the two strikes, figures dropped, are one cause
  EXPECT_NE(c.causes[0].first.find("struck greenb"), std::string::npos) << c.causes[0].first;
}

TEST(DisturbanceTables, ExtraTimeIsAgainstTheUndisturbedBatchOfTheSameModeAndHandling) {
  std::vector<DisturbanceCell> cells{
      disturbance_cell("ac", "replan", 0.0, {problem(false, -1, 0, true, 40.0)}, {}),
      disturbance_cell("ac", "replan", 0.05, {problem(true, 48, 1, true, 46.5, 1)}, {}),
      disturbance_cell("ac", "none", 0.05, {problem(true, 48, 1, false, 12.0)}, {}),
      disturbance_cell("sa", "replan", 0.0, {problem(false, -1, 0, true, 30.0)}, {}),
      disturbance_cell("sa", "replan", 0.05, {problem(true, 48, 0, true, 31.0)}, {}),
  };
  set_extra_time(cells);
  EXPECT_DOUBLE_EQ(cells[0].extra_sim_s, 0.0);
  EXPECT_DOUBLE_EQ(cells[1].extra_sim_s, 6.5);
  EXPECT_TRUE(std::isnan(cells[2].extra_sim_s));  // no undisturbed "none" batch to compare with
  EXPECT_DOUBLE_EQ(cells[4].extra_sim_s, 1.0);
  const CsvTable t = parse_csv(disturbance_csv(cells), "disturbances.csv", true);
  ASSERT_EQ(t.rows.size(), 5u);
  EXPECT_EQ(t.rows[1][t.column("handling")], "replan");
  EXPECT_EQ(t.rows[1][t.column("size_m")], "0.0500");
  EXPECT_EQ(t.rows[1][t.column("extra_sim_s")], "6.500");
  EXPECT_EQ(t.rows[2][t.column("extra_sim_s")], "");
  EXPECT_EQ(t.rows[0][t.column("moved_mm_mean")], "");
  const std::string md = disturbance_markdown(cells);
  EXPECT_NE(md.find("ac:"), std::string::npos);
  EXPECT_NE(md.find("sa:"), std::string::npos);
  EXPECT_NE(md.find("| replan | 5.0 | 1/1 | 48.0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| handling | slid (cm) |"), std::string::npos) << md;
  EXPECT_EQ(t.rows[1][t.column("kind")], "slide");
}

TEST(DisturbanceTables, TheHandlingsAreNamedAndAnUnknownOneListsThem) {
  ASSERT_EQ(disturbance_handlings().size(), 6u);
  EXPECT_EQ(disturbance_handling("segment+replan").follow_target, "segment_start");
  EXPECT_EQ(disturbance_handling("adapt").follow_target, "continuous");
  EXPECT_FALSE(disturbance_handling("adapt").replan);
  EXPECT_EQ(disturbance_handling("replan").follow_target, "schema_start");
  EXPECT_TRUE(disturbance_handling("adapt+replan").replan);
  try {
    (void)disturbance_handling("dodge");
    FAIL() << "an unknown handling was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("none, adapt, replan, adapt+replan, segment, segment+replan"), std::string::npos) << e.what();
  }
}
