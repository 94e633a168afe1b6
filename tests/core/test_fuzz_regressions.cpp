// Inputs the fuzzers (tests/fuzz, scripts/fuzz.sh) found, each with the error it must now give.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "core/motion/primitive.hpp"
#include "core/pddl/parser.hpp"
#include "core/planning/planner.hpp"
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

TEST(FuzzRegression, AnOperatorWithoutPreconditionGroundsWideAndTheSearchKeepsItsLimits) {
  // fuzz_pddl, 2026-12-16 (CI): the mutator commented out gripper's pick precondition, so pick
  // grounds to every (object, room, gripper) tuple and each state has hundreds of successors;
  // 2000 expansions took over 1 s under the sanitizers. The planner must stop at its limits
  const std::string text = pddl::read_text_file(data("pddl-gripper-pick-without-precondition.pddl"));
  const auto cut = text.find('\0');
  ASSERT_NE(cut, std::string::npos);
  const pddl::Domain d = pddl::parse_domain(text.substr(0, cut), "domain.pddl");
  const pddl::Problem p = pddl::parse_problem(text.substr(cut + 1), "problem.pddl", d);
  planning::SearchConfig config;
  config.limits.max_expansions = 500;
  const auto o = planning::plan_problem(d, p, config);
  EXPECT_GE(o.num_actions, 8 * 8 * 8) << "pick grounds to every argument tuple";
  EXPECT_TRUE(o.status == planning::SearchStatus::Solved || o.status == planning::SearchStatus::LimitReached);
  EXPECT_LE(o.stats.expanded, 500u);
}

TEST(FuzzRegression, APrimitiveWhoseEntryReachMayRunForeverIsRefused) {
  // fuzz_primitive_text, 2026-12-18 (a 5-minute run): max_entry_duration 3e90 s and an entry
  // goal 780 m away made generate() step the reach for ever (a hang over 1 s); a damaged
  // database would have frozen the robot the same way. The reader now bounds the reach
  std::ifstream in(data("primitive-endless-entry-reach.txt"), std::ios::binary);
  const std::string text{std::istreambuf_iterator<char>(in), {}};
  ASSERT_FALSE(text.empty());
  try {
    (void)motion::deserialize_primitive(text);
    FAIL() << "the primitive was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_entry_duration must be in (0, 600] s"), std::string::npos) << e.what();
  }
}

TEST(FuzzRegression, AFileNameTheSystemRefusesIsAScenarioErrorAtItsLine) {
  // fuzz_scenario, 2026-12-18 (a 5-minute run): a scene path with a component longer than
  // NAME_MAX made std::filesystem::exists throw filesystem_error ("File name too long") out of
  // the loader, which ended the process
  try {
    (void)scenario::load_scenario(data("scenario-name-too-long.yaml"), OCTAMP_SOURCE_DIR);
    FAIL() << "the scenario was accepted";
  } catch (const scenario::ScenarioError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("scenario-name-too-long.yaml:3:"), std::string::npos) << what;
    EXPECT_NE(what.find("cannot be looked up: File name too long"), std::string::npos) << what;
  }
}
