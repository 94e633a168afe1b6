// Scripted pick-and-place through the Cartesian interface moves a box from every table part to
// every other part and onto another box, the bottle and a cup by their side, judged from the
// final physical poses. CI runs a few jittered starts per trial (OCTAMP_PICK_PLACE_STARTS, default
// 3); experiments/sim_bench/pick_place_rates measures the full 100.

#include <cstdlib>
#include <ostream>

#include "sim/control/trials.hpp"
#include "tests/sim/sim_test_support.hpp"

namespace octamp::sim {

// names the trial in gtest's messages instead of dumping its bytes
void PrintTo(const TrialSpec& spec, std::ostream* os) { *os << spec.label(); }

namespace {

int startsPerTrial() {
  const char* env = std::getenv("OCTAMP_PICK_PLACE_STARTS");
  return env != nullptr ? std::max(1, std::atoi(env)) : 3;
}

class PickPlace : public testing::MujocoWarningsFail, public ::testing::WithParamInterface<TrialSpec> {};

TEST_P(PickPlace, SucceedsFromJitteredStarts) {
  const TrialSpec& spec = GetParam();
  const bool containers = spec.kind == TrialSpec::Kind::ContainerBySide || spec.kind == TrialSpec::Kind::Pour;
  const Model model = Model::scene(containers ? "pouring" : "stacking");
  const int starts = startsPerTrial();
  int ok = 0;
  for (int seed = 1; seed <= starts; ++seed) {
    const TrialOutcome o = runTrial(model, spec, static_cast<std::uint64_t>(seed));
    EXPECT_TRUE(o.success) << spec.label() << ", seed " << seed << ": " << o.failure;
    ok += o.success ? 1 : 0;
  }
  EXPECT_GE(ok, static_cast<int>(0.98 * starts)) << spec.label();
}

std::string trialName(const ::testing::TestParamInfo<TrialSpec>& info) {
  std::string name = info.param.label();
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(StandardTrials, PickPlace, ::testing::ValuesIn(standardTrials()), trialName);

TEST(PickPlaceJudge, AFailedPlacementIsReportedFromThePhysics) {
  // a trial whose goal is off the table cannot succeed: the judge must say so
  const Model model = Model::scene("stacking");
  TrialSpec spec{TrialSpec::Kind::BoxToPart, "whiteB", "tablel", "tabler", ""};
  spec.to_part = "tablel";  // placing back onto its own start part is fine...
  const TrialOutcome same = runTrial(model, spec, 1);
  EXPECT_TRUE(same.success) << same.failure;
  spec.onto = "";
  spec.kind = TrialSpec::Kind::BoxOnBox;
  spec.onto = "whiteB";  // ...but stacking a box on itself never ends on top of itself
  const TrialOutcome self = runTrial(model, spec, 1);
  EXPECT_FALSE(self.success);
}

}  // namespace
}  // namespace octamp::sim
