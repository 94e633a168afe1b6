// Changed scenes run with no code of their own: the first problems of every variant under
// scenarios/variants/, taught from an empty database (AC) and then replayed with the teacher off.
// This is CI's slice of the variant suite (not in the sanitized quick set: a pouring problem
// takes ten seconds); scripts/variant_table.sh gives the 30-problem table.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "core/execution/execution_report.hpp"
#include "sim/execution/execution_loop.hpp"
#include "tests/scenario_files.hpp"
#include "tests/scratch_path.hpp"

namespace {

using namespace octamp;

schemadb::SchemaDatabase scratchDb(const std::string& path) {
  std::filesystem::remove(path);
  schemadb::OpenOptions o;
  o.sync_to_disk = false;
  return schemadb::SchemaDatabase(path, o);
}

}  // namespace

class Variant : public ::testing::TestWithParam<std::string> {};

// Variants on which the teacher's own demonstrations still fail in these first problems
// (docs/experiments.md, "Changed scenes", has the 30-problem figures): there the run must end
// where the physics says and name the cause; everywhere else it must be solved without one.
// On 4 cm narrower parts a side set-down of a cup on the middle part strikes the bottle beside it.
const std::vector<std::string> kTeacherStillFails = {"scenarios/variants/pouring-parts-4cm-narrower/scenario.yaml"};

TEST_P(Variant, ItsFirstProblemsAreTaughtAndSolvedWithoutAFailure) {
  const sim::TaskScene scene(scenario::load_scenario(std::filesystem::path(OCTAMP_SOURCE_DIR) / GetParam(), OCTAMP_SOURCE_DIR));
  const bool known_gap = std::find(kTeacherStillFails.begin(), kTeacherStillFails.end(), GetParam()) != kTeacherStillFails.end();
  auto db = scratchDb(test::scratch_path("variant.sqlite").string());
  sim::TeachingOracle teacher(scene, 7);
  sim::ExecutionLoop taught(scene, db, &teacher);
  // a pouring problem costs ten times a stacking one: one of those (and its replay), four of these
  const std::uint64_t problems = scene.spec().task == "pouring" ? 1 : 4;
  for (std::uint64_t s = 1; s <= problems; ++s) {
    const auto r = taught.solve(s);
    const std::string report = GetParam() + " seed " + std::to_string(s) + ": " + execution::to_json(r, execution::JsonTimings::Omit);
    if (known_gap) {
      EXPECT_FALSE(r.end.empty()) << report;
      for (const auto& a : r.actions) {
        if (!a.ok) {
          EXPECT_FALSE(a.cause.empty()) << report;
        }
      }
      continue;
    }
    EXPECT_TRUE(r.solved) << report;
    EXPECT_EQ(r.failures, 0) << report;
  }
  if (known_gap) return;
  // what the teacher taught plays back on its own
  sim::ExecutionLoop alone(scene, db, nullptr);
  const auto again = alone.solve(1);
  EXPECT_TRUE(again.solved) << execution::to_json(again, execution::JsonTimings::Omit);
  EXPECT_EQ(again.demonstrations, 0);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, Variant, ::testing::ValuesIn(test::variant_scenarios()), test::scenario_test_name);
