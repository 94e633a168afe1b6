#pragma once
// Shared by the sim tests: a fixture that fails the test on any MuJoCo warning, and helpers.

#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include "sim/control/robot.hpp"

#include <string>
#include <vector>

namespace octamp::sim::testing {

/// Fails the running test if MuJoCo reports a warning through its (process-wide) handler; the
/// handler is only swapped for the duration of one test, so suites stay independent.
class MujocoWarningsFail : public ::testing::Test {
 protected:
  void SetUp() override {
    warnings().clear();
    previous_ = mju_user_warning;
    mju_user_warning = [](const char* message) { warnings().emplace_back(message); };
  }
  void TearDown() override {
    mju_user_warning = previous_;
    for (const std::string& w : warnings()) {
      ADD_FAILURE() << "MuJoCo warning: " << w;
    }
  }
  static std::vector<std::string>& warnings() {
    static std::vector<std::string> list;
    return list;
  }

 private:
  void (*previous_)(const char*) = nullptr;
};

/// A scene with the robot at its rest posture, as every run starts: the model, a world on it and
/// the robot. Tests unpack it with `auto& [model, world, robot] = cell;`.
struct RestingCell {
  explicit RestingCell(const std::string& scene) : model(Model::scene(scene)), world(model), robot(model) {
    setArmConfiguration(world, robot.arm().layout(), robot.arm().config().posture);
  }
  RestingCell(const RestingCell&) = delete;  // world and robot point at the model
  RestingCell& operator=(const RestingCell&) = delete;

  Model model;
  World world;
  Robot robot;
};

}  // namespace octamp::sim::testing
