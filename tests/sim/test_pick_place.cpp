// Scripted pick-and-place through the Cartesian interface moves a box from every table part to
// every other part and onto another box, the bottle and a cup by their side, judged from the
// final physical poses, over 100 jittered starts per trial with at least 98 % success, as the
// world issue asks (about 3 min of CI with ctest -j2). OCTAMP_PICK_PLACE_STARTS lowers the count
// for quick local runs; experiments/sim_bench/pick_place_rates prints the rates.

#include <cmath>
#include <cstdlib>
#include <string>
#include <ostream>

#include "sim/control/trials.hpp"
#include "tests/sim/sim_test_support.hpp"

namespace octamp::sim {

// names the trial in gtest's messages instead of dumping its bytes
void PrintTo(const TrialSpec& spec, std::ostream* os) { *os << spec.label(); }

namespace {

int startsPerTrial() {
  const char* env = std::getenv("OCTAMP_PICK_PLACE_STARTS");
  return env != nullptr ? std::max(1, std::atoi(env)) : 100;
}

class PickPlace : public testing::MujocoWarningsFail, public ::testing::WithParamInterface<TrialSpec> {};

TEST_P(PickPlace, SucceedsFromJitteredStarts) {
  const TrialSpec& spec = GetParam();
  const bool containers = spec.kind == TrialSpec::Kind::ContainerBySide || spec.kind == TrialSpec::Kind::Pour;
  const Model model = Model::scene(containers ? "pouring" : "stacking");
  const int starts = startsPerTrial();
  int ok = 0;
  std::string failures;
  for (int seed = 1; seed <= starts; ++seed) {
    const TrialOutcome o = runTrial(model, spec, static_cast<std::uint64_t>(seed));
    ok += o.success ? 1 : 0;
    if (!o.success) failures += "\n  seed " + std::to_string(seed) + ": " + o.failure;
  }
  // at least 98 %: 98 of 100, and every start when only a few are run
  const int required = static_cast<int>(std::ceil(0.98 * starts));
  EXPECT_GE(ok, required) << spec.label() << ": " << ok << " of " << starts << failures;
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
