#pragma once
// Shared by the sim tests: a fixture that fails the test on any MuJoCo warning, and helpers.

#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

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

}  // namespace octamp::sim::testing
