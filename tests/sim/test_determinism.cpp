// Same commands from the same state give bit-identical trajectories; save/restore and clone
// continue a run exactly.

#include <utility>
#include <vector>

#include "sim/control/scripted.hpp"
#include "sim/world/error.hpp"
#include "tests/sim/sim_test_support.hpp"

namespace octamp::sim {
namespace {

using Determinism = testing::MujocoWarningsFail;

std::vector<double> qpos(const World& world) {
  return {world.raw()->qpos, world.raw()->qpos + world.rawModel()->nq};
}

/// Every step of a scripted pick-and-place: qpos, qvel and the controls written, concatenated.
std::vector<std::vector<double>> pickAndPlace(const Model& model) {
  World world(model);
  Robot robot(model);
  setArmConfiguration(world, robot.arm().layout(), robot.arm().config().posture);
  std::vector<std::vector<double>> trajectory;
  robot.setObserver([&](const World& w) {
    const mjData* d = w.raw();
    const mjModel* m = w.rawModel();
    std::vector<double> row(d->qpos, d->qpos + m->nq);
    row.insert(row.end(), d->qvel, d->qvel + m->nv);
    row.insert(row.end(), d->ctrl, d->ctrl + m->nu);
    trajectory.push_back(std::move(row));
  });
  EXPECT_TRUE(pickFromTop(world, robot, "whiteB").ok);
  EXPECT_TRUE(placeFromTop(world, robot, Eigen::Vector3d(0.55, 0.0, 0.7751)).ok);
  return trajectory;
}

TEST_F(Determinism, SameCommandsGiveBitIdenticalTrajectories) {
  const Model model = Model::scene("stacking");
  const auto first = pickAndPlace(model);
  const auto second = pickAndPlace(model);
  ASSERT_GT(first.size(), 1000U);  // a real run: several seconds of 5 ms steps
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t step = 0; step < first.size(); ++step) {
    // exact, not near: the whole state and the controls at every step
    ASSERT_EQ(first[step], second[step]) << "first difference at step " << step;
  }
}

TEST_F(Determinism, RestoredStateReplaysBitIdentically) {
  testing::RestingCell cell("pouring");
  auto& [model, world, robot] = cell;
  robot.arm().setTarget({Eigen::Vector3d(0.5, -0.1, 0.95), robot.arm().tcpPose(world).orientation});
  robot.wait(world, 0.5);
  const WorldState saved = world.saveState();
  World copy = world.clone();
  // record the controls the robot produces, then replay them on the restored state
  std::vector<std::vector<double>> controls;
  robot.setObserver([&](const World& w) { controls.emplace_back(w.raw()->ctrl, w.raw()->ctrl + w.rawModel()->nu); });
  robot.wait(world, 0.5);
  const std::vector<double> expected = qpos(world);

  for (World* replay : {&world, &copy}) {
    if (replay == &world) world.restoreState(saved);
    // the same call sequence as Robot::step: controls are written between the two halves
    for (const std::vector<double>& ctrl : controls) {
      replay->stepBegin();
      std::copy(ctrl.begin(), ctrl.end(), replay->rawMutable()->ctrl);
      replay->stepEnd();
    }
    EXPECT_EQ(qpos(*replay), expected) << (replay == &world ? "restored" : "clone");
  }
}

TEST_F(Determinism, AWorldMadeOfARecycledDataRunsAsANewOne) {
  const Model model = Model::scene("stacking");
  const auto fresh = pickAndPlace(model);
  // a data given back dirty (a run's whole state, contacts, warm start) and handed out again
  // by World and by clone must behave as mj_makeData's and mj_copyData's
  {
    World used(model);
    Robot robot(model);
    robot.arm().setTarget({Eigen::Vector3d(0.5, -0.1, 0.95), robot.arm().tcpPose(used).orientation});
    robot.wait(used, 0.3);
    World copy = used.clone();
  }
  EXPECT_GE(model.dataPool().idle(), 2U);
  EXPECT_EQ(pickAndPlace(model), fresh);

  World world(model);
  Robot robot(model);
  robot.arm().setTarget({Eigen::Vector3d(0.5, 0.1, 0.9), robot.arm().tcpPose(world).orientation});
  robot.wait(world, 0.3);
  std::vector<double> via_pool, via_mujoco;
  {
    World copy = world.clone();
    Robot twin = robot;
    twin.wait(copy, 0.3);
    via_pool = qpos(copy);
  }
  robot.wait(world, 0.3);
  EXPECT_EQ(qpos(world), via_pool) << "a clone from the pool continues as the original";
}

TEST_F(Determinism, RestoreRejectsAStateOfAnotherModel) {
  const Model stacking = Model::scene("stacking");
  const Model pouring = Model::scene("pouring");
  World a(stacking);
  World b(pouring);
  EXPECT_THROW(b.restoreState(a.saveState()), SimError);
}

}  // namespace
}  // namespace octamp::sim
