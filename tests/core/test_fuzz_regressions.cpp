// Inputs the fuzzers (tests/fuzz, scripts/fuzz.sh) found, each with the error it must now give.
#include <gtest/gtest.h>

#include <string>

#include "core/scenario/scenario_spec.hpp"

using namespace octamp;

namespace {

std::string data(const std::string& leaf) { return std::string(OCTAMP_SOURCE_DIR) + "/tests/core/data/fuzz/" + leaf; }

}  // namespace

TEST(FuzzRegression, AMappingWhereAScenarioKeyBelongsIsAScenarioErrorAtItsLine) {
  // fuzz_scenario, 2026-12-16: `- {name: bottle, type: bottle, body: bottle}: pouring` made an
  // object's key a mapping; yaml-cpp's BadConversion escaped the loader and ended the process
  try {
    (void)scenario::load_scenario(data("scenario-mapping-as-key.yaml"), OCTAMP_SOURCE_DIR);
    FAIL() << "the scenario was accepted";
  } catch (const scenario::ScenarioError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("scenario-mapping-as-key.yaml:9:"), std::string::npos) << what;
    EXPECT_NE(what.find("must be a name, not a list or mapping"), std::string::npos) << what;
  }
}
