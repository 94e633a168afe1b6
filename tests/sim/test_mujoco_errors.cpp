// An error MuJoCo raises (mju_error) becomes a MuJoCoError naming MuJoCo's message and the process
// goes on; MuJoCo's warnings are kept by the World whose call raised them.

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <thread>

#include "sim/world/error.hpp"
#include "sim/world/mujoco_errors.hpp"
#include "sim/world/world.hpp"

namespace octamp::sim {
namespace {

// MuJoCo's stack cut to 300 numbers: enough while the boxes fall freely, too small for the
// contact solve once they land (about 740 numbers)
constexpr const char* kSmallStack = R"(
<mujoco>
  <size nstack="300"/>
  <worldbody>
    <geom type="plane" size="1 1 0.1"/>
    <body pos="0 0 0.2"><freejoint/><geom type="box" size="0.05 0.05 0.05"/></body>
    <body pos="0.2 0 0.2"><freejoint/><geom type="box" size="0.05 0.05 0.05"/></body>
  </worldbody>
</mujoco>)";

constexpr int kStepsToLand = 500;  // 1 s at MuJoCo's default 2 ms

TEST(MuJoCoErrors, AStackOverflowInAStepIsAMuJoCoErrorNamingTheModelAndTheCause) {
  const Model model = Model::fromXmlString(kSmallStack, "small-stack.xml");
  World world(model);  // nothing touches yet: the first computation fits
  try {
    world.step(kStepsToLand);
    FAIL() << "the contact solve must overflow a 300-number stack";
  } catch (const MuJoCoError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("small-stack.xml"), std::string::npos) << what;
    EXPECT_NE(what.find("mj_step"), std::string::npos) << what;
    EXPECT_NE(what.find("Stack overflow"), std::string::npos) << what;
    EXPECT_NE(what.find("nstack"), std::string::npos) << what;
  }
  EXPECT_EQ(world.raw()->pstack, 0) << "the stack MuJoCo was cut off in is given back";
  // the run goes on from a sound state: the boxes fall again until they land
  world.reset();
  EXPECT_NO_THROW(world.step(10));
}

TEST(MuJoCoErrors, WhatHandlesADivergenceHandlesAMuJoCoError) {
  const Model model = Model::fromXmlString(kSmallStack, "small-stack.xml");
  World world(model);
  EXPECT_THROW(world.step(kStepsToLand), DivergenceError);
}

TEST(MuJoCoErrors, EachThreadGetsItsOwnError) {
  const Model model = Model::fromXmlString(kSmallStack, "small-stack.xml");
  std::string caught[2];
  auto run = [&](int i) {
    World world(model);
    try {
      world.step(kStepsToLand);
    } catch (const MuJoCoError& e) {
      caught[i] = e.what();
    }
  };
  std::thread a(run, 0), b(run, 1);
  a.join();
  b.join();
  for (const std::string& what : caught) EXPECT_NE(what.find("Stack overflow"), std::string::npos) << what;
}

TEST(MuJoCoErrors, ACallWithoutDataReturnsMuJoCosMessage) {
  installMuJoCoHandlers();
  const auto error = catchMuJoCoError(nullptr, [] { mju_error("raised on purpose"); });
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(*error, "raised on purpose");
  EXPECT_FALSE(catchMuJoCoError(nullptr, [] {}).has_value());
}

// an error outside any guarded call cannot be returned from (MuJoCo would go on past it): the
// process stops with MuJoCo's message rather than waiting for Enter as MuJoCo's own handler does
TEST(MuJoCoErrorsDeathTest, AnErrorOutsideAGuardedCallStopsWithMuJoCosMessage) {
  installMuJoCoHandlers();
  EXPECT_DEATH(mju_error("raised on purpose"), "MuJoCo error outside a guarded call.*raised on purpose");
}

TEST(MuJoCoWarnings, AWorldKeepsTheWarningsItsCallsRaised) {
  const Model model = Model::fromXmlString(R"(
<mujoco>
  <worldbody><body><joint name="slide" type="slide" axis="0 0 1"/><geom type="sphere" size="0.1"/></body></worldbody>
  <actuator><motor name="push" joint="slide"/></actuator>
</mujoco>)",
                                           "nan-control.xml");
  World world(model);
  EXPECT_TRUE(world.warnings().empty());
  world.rawMutable()->ctrl[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(world.step(), DivergenceError);
  ASSERT_EQ(world.warnings().size(), 1u);
  EXPECT_NE(world.warnings()[0].find("Nan, Inf or huge value in CTRL"), std::string::npos) << world.warnings()[0];
  world.reset();
  EXPECT_TRUE(world.warnings().empty()) << "warnings belong to the run reset";
}

}  // namespace
}  // namespace octamp::sim
