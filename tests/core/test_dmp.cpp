// Position DMP: reproduction of its demonstration, new goals, time scaling, fitting errors.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/motion/dmp.hpp"
#include "learning_fixtures.hpp"

namespace octamp::motion {
namespace {

constexpr double kDt = 0.002;  // 500 Hz, the control rate the primitives are generated at

double rmse(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  EXPECT_EQ(a.size(), b.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) sum += (a[i] - b[i]).squaredNorm();
  return std::sqrt(sum / static_cast<double>(a.size()));
}

class DmpTest : public ::testing::Test {
 protected:
  testing::ShapedDemo demo = testing::make_shaped_demo({0.15, 0.0, 0.1}, {0.0, 0.05, 0.12}, 2.0, 500.0);
  std::vector<Eigen::Vector3d> positions = testing::positions_of(demo.poses);
  Dmp dmp = Dmp::fit(demo.times, positions);
};

TEST_F(DmpTest, ReproducesDemonstrationWithinOneMillimetreRmse) {
  const auto rollout = dmp.rollout(kDt);
  ASSERT_EQ(rollout.size(), positions.size());
  EXPECT_LT(rmse(rollout, positions), 1e-3);
  EXPECT_LT((rollout.back() - positions.back()).norm(), 1e-3);
}

TEST_F(DmpTest, ReachesNewGoalsWithinOneMillimetre) {
  const Eigen::Vector3d goals[] = {{0.05, 0.1, 0.2}, {-0.1, 0.0, 0.05}, {0.02, -0.08, 0.15}, {0.3, 0.2, 0.0}};
  for (const auto& goal : goals) {
    const auto rollout = dmp.rollout(dmp.demo_start(), goal, dmp.demo_duration(), kDt, dmp.demo_duration());
    EXPECT_LT((rollout.back() - goal).norm(), 1e-3) << goal.transpose();
  }
}

TEST_F(DmpTest, TimeScalingStretchesTheSameShape) {
  const double tau = 2.0 * dmp.demo_duration();
  const auto slow = dmp.rollout(dmp.demo_start(), dmp.demo_goal(), tau, kDt, tau);
  ASSERT_EQ(slow.size(), 2 * positions.size() - 1);
  // sample 2i of the slow motion is where the demonstration was at sample i
  double worst = 0.0;
  for (std::size_t i = 0; i < positions.size(); ++i) worst = std::max(worst, (slow[2 * i] - positions[i]).norm());
  EXPECT_LT(worst, 3e-3);
  EXPECT_LT((slow.back() - dmp.demo_goal()).norm(), 1e-3);
}

TEST_F(DmpTest, FitsNonUniformSampling) {
  // drop every third sample: the regression must not assume a fixed step
  std::vector<double> t;
  std::vector<Eigen::Vector3d> p;
  for (std::size_t i = 0; i < positions.size(); ++i)
    if (i % 3 != 1 || i + 1 == positions.size()) {
      t.push_back(demo.times[i]);
      p.push_back(positions[i]);
    }
  const Dmp sparse = Dmp::fit(t, p);
  EXPECT_LT(rmse(sparse.rollout(kDt), positions), 1.5e-3);
}

TEST_F(DmpTest, FitIsRobustToSensorNoise) {
  // 0.5 mm of position noise, as a tracker or a simulated sensor might add
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 5e-4);
  auto noisy = positions;
  for (auto& p : noisy) p += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  const Dmp smoothed = Dmp::fit(demo.times, noisy);
  const Dmp raw = Dmp::fit(demo.times, noisy, DmpConfig{}, DerivativeOptions{/*smoothing_sigma=*/0.0});
  const auto clean_start = positions.front();
  const auto clean_goal = positions.back();
  const double with_smoothing = rmse(smoothed.rollout(clean_start, clean_goal, 2.0, kDt, 2.0), positions);
  const double without = rmse(raw.rollout(clean_start, clean_goal, 2.0, kDt, 2.0), positions);
  EXPECT_LT(with_smoothing, 1e-3);
  EXPECT_GT(without, 5e-3) << "plain second differences should be visibly worse, else the test shows nothing";
}

TEST(EstimateKinematics, RecoversDerivativesOfAPolynomial) {
  std::vector<double> t;
  std::vector<Eigen::Vector3d> y;
  for (int i = 0; i <= 200; ++i) {
    const double s = 0.005 * i;
    t.push_back(s);
    y.emplace_back(s * s, 2.0 * s, 1.0 - s * s * s);
  }
  const Kinematics k = estimate_kinematics(t, y);
  for (std::size_t i = 0; i < t.size(); i += 10) {
    // quadratics are fitted exactly, wherever the window is
    EXPECT_NEAR(k.velocity[i].x(), 2.0 * t[i], 1e-9);
    EXPECT_NEAR(k.acceleration[i].x(), 2.0, 1e-6);
    EXPECT_NEAR(k.velocity[i].y(), 2.0, 1e-9);
    // a cubic's acceleration is exact where the ±60 ms window is symmetric, slightly biased at the ends
    const bool interior = t[i] >= 0.06 && t[i] <= t.back() - 0.06;
    EXPECT_NEAR(k.acceleration[i].z(), -6.0 * t[i], interior ? 1e-6 : 0.2) << "t=" << t[i];
  }
}

TEST(Dmp, RejectsBadDemonstrations) {
  const std::vector<double> t{0.0, 0.1, 0.1};
  const std::vector<Eigen::Vector3d> p(3, Eigen::Vector3d::Zero());
  EXPECT_THROW((void)Dmp::fit(t, p), std::invalid_argument);
  EXPECT_THROW((void)Dmp::fit(std::vector<double>{0.0, 0.1}, std::vector<Eigen::Vector3d>(2)), std::invalid_argument);
  DmpConfig c;
  c.basis_count = 1;
  EXPECT_THROW((void)PhaseBasis(c), std::invalid_argument);
}

TEST(PhaseBasis, ActivationsAreNormalisedAndScaledByPhase) {
  const PhaseBasis basis(DmpConfig{});
  DmpActivations a;
  for (double x : {1.0, 0.5, 0.1, 0.02}) {
    basis.activations(x, a);
    EXPECT_NEAR(a.sum(), x, 1e-12);
    EXPECT_GE(a.minCoeff(), 0.0);
  }
}

}  // namespace
}  // namespace octamp::motion
