#include "core/train/objective.h"

#include <cmath>

#include "core/nn/derivatives.h"
#include "core/nn/uniform_random.h"
#include "core/train/train_result.h"
#include "gtest/gtest.h"

namespace gyrocomp {
namespace {

Dataset RandomDataset(Eigen::Index n, std::uint64_t seed) {
  SplitMix64 random(seed);
  Dataset d{Eigen::MatrixXd(3, n), Eigen::VectorXd(n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) d.x(k, i) = random.NextSymmetricUnit();
    d.y[i] = std::cos(d.x(0, i) + d.x(1, i)) - d.x(2, i);
  }
  return d;
}

TEST(ObjectiveTest, WithoutDecayPerfIsMse) {
  const Network net = Network::CreateRandom({3, 5, 1}, 1).value();
  const Dataset data = RandomDataset(100, 2);
  EXPECT_EQ(Perf(net, data, 0.0), MeanSquaredError(net, data.x, data.y));
}

TEST(ObjectiveTest, DecayAddsMeanSquaredParameterTimesFactor) {
  const Network net = Network::CreateRandom({3, 5, 1}, 3).value();
  const Dataset data = RandomDataset(100, 4);
  const double mse = MeanSquaredError(net, data.x, data.y);
  const double msw = net.params().squaredNorm() / net.num_params();
  EXPECT_NEAR(Perf(net, data, 0.2), mse + 0.2 * msw, 1e-15);
}

TEST(ObjectiveTest, BoundedPerfDecidesLikeTheFullPerf) {
  const Network net = Network::CreateRandom({3, 5, 1}, 7).value();
  const Dataset data = RandomDataset(500, 8);
  const double perf = Perf(net, data, 0.1);
  EXPECT_EQ(Perf(net, data, 0.1, perf), perf);
  EXPECT_GT(Perf(net, data, 0.1, 0.5 * perf), 0.5 * perf);
}

TEST(ObjectiveTest, GradientWithDecayMatchesCentralDifferences) {
  Network net = Network::CreateRandom({3, 2, 3, 1}, 5).value();
  const Dataset data = RandomDataset(80, 6);
  constexpr double kDecay = 0.3;
  Eigen::VectorXd gradient;
  const double perf = PerfGradient(net, data, kDecay, &gradient);
  EXPECT_EQ(perf, Perf(net, data, kDecay));
  const Eigen::VectorXd p = net.params();
  for (int j = 0; j < net.num_params(); ++j) {
    Eigen::VectorXd q = p;
    q[j] += 1e-5;
    net.set_params(q);
    const double plus = Perf(net, data, kDecay);
    q[j] = p[j] - 1e-5;
    net.set_params(q);
    const double minus = Perf(net, data, kDecay);
    net.set_params(p);
    const double numeric = (plus - minus) / 2e-5;
    EXPECT_NEAR(gradient[j], numeric, 1e-6 * std::fabs(numeric) + 1e-10) << j;
  }
}

TEST(ObjectiveTest, StopReasonNamesAreStable) {
  EXPECT_EQ(StopReasonName(StopReason::kMaxEpochs), "max_epochs");
  EXPECT_EQ(StopReasonName(StopReason::kGoal), "goal");
  EXPECT_EQ(StopReasonName(StopReason::kMinGrad), "min_grad");
  EXPECT_EQ(StopReasonName(StopReason::kValidation), "validation");
  EXPECT_EQ(StopReasonName(StopReason::kMaxMu), "max_mu");
}

}  // namespace
}  // namespace gyrocomp
