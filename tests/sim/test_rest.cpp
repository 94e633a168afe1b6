// Everything at rest stays within 1 mm over 10 s of simulated time, robot holding its posture.

#include "sim/control/robot.hpp"
#include "sim/world/water.hpp"
#include "tests/sim/sim_test_support.hpp"

namespace octamp::sim {
namespace {

using Rest = testing::MujocoWarningsFail;

void expectRestsFor10Seconds(const char* scene) {
  testing::RestingCell cell(scene);
  auto& [model, world, robot] = cell;
  std::vector<int> bodies;
  for (const std::string& name : world.objectNames()) bodies.push_back(model.bodyId(name));
  const Water water(model);
  for (const int bead : water.bodies()) bodies.push_back(bead);
  std::vector<Eigen::Vector3d> start;
  for (const int b : bodies) start.push_back(world.bodyPose(b).position);
  const Eigen::Vector3d tcp_start = robot.arm().tcpPose(world).position;

  robot.wait(world, 10.0);

  double worst = 0.0;
  std::string worst_name;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const double moved = (world.bodyPose(bodies[i]).position - start[i]).norm();
    if (moved > worst) {
      worst = moved;
      worst_name = model.bodyName(bodies[i]);
    }
  }
  EXPECT_LT(worst, 1e-3) << scene << ": " << worst_name << " moved " << worst << " m";
  EXPECT_LT((robot.arm().tcpPose(world).position - tcp_start).norm(), 1e-3) << scene << ": the arm sagged";
}

TEST_F(Rest, StackingSceneStaysWithinOneMillimetre) { expectRestsFor10Seconds("stacking"); }

TEST_F(Rest, PouringSceneWithWaterStaysWithinOneMillimetre) { expectRestsFor10Seconds("pouring"); }

}  // namespace
}  // namespace octamp::sim
