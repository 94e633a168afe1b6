// A diverging simulation is reported as DivergenceError instead of crashing or going on.

#include <limits>

#include "sim/world/error.hpp"
#include "sim/world/world.hpp"
#include "tests/sim/sim_test_support.hpp"

namespace octamp::sim {
namespace {

// MuJoCo's warnings are expected here; keep them off the console for the test's duration
class ExpectedWarnings : public ::testing::Test {
 protected:
  void SetUp() override {
    previous_ = mju_user_warning;
    mju_user_warning = [](const char*) {};
  }
  void TearDown() override { mju_user_warning = previous_; }

 private:
  void (*previous_)(const char*) = nullptr;
};

constexpr const char* kSpring = R"(
<mujoco>
  <option timestep="0.01" gravity="0 0 0"/>
  <worldbody>
    <body>
      <joint name="slide" type="slide" axis="0 0 1" stiffness="1e9"/>
      <geom type="sphere" size="0.1" mass="0.01"/>
    </body>
  </worldbody>
  <actuator><motor name="push" joint="slide"/></actuator>
</mujoco>)";

TEST_F(ExpectedWarnings, AnUnstableSpringThrowsDivergenceError) {
  const Model model = Model::fromXmlString(kSpring, "spring.xml");
  World world(model);
  world.rawMutable()->qpos[0] = 0.01;
  try {
    world.step(2000);
    FAIL() << "a stiff spring integrated explicitly at 10 ms must diverge";
  } catch (const DivergenceError& e) {
    EXPECT_NE(std::string(e.what()).find("spring.xml"), std::string::npos) << e.what();
  }
}

TEST_F(ExpectedWarnings, ANanControlThrowsDivergenceError) {
  const Model model = Model::fromXmlString(kSpring, "spring.xml");
  World world(model);
  world.rawMutable()->ctrl[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(world.step(), DivergenceError);
}

TEST_F(ExpectedWarnings, ResetClearsTheDivergence) {
  const Model model = Model::fromXmlString(kSpring, "spring.xml");
  World world(model);
  world.rawMutable()->ctrl[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(world.step(), DivergenceError);
  world.reset();
  try {
    world.step(10);
  } catch (const SimError& e) {
    FAIL() << e.what();
  }
}

}  // namespace
}  // namespace octamp::sim
