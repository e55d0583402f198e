#include "core/train/early_stopping.h"

#include <vector>

#include "gtest/gtest.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

// A {1, 1} network y = b on the validation point x = 0, y = 0 has
// validation mse b^2, so a sequence of biases drives the validation perf.
Network NetWithBias(double b) {
  Network net = Network::Create({1, 1}).value();
  Eigen::VectorXd p(2);
  p << 0.0, b;
  net.set_params(p);
  return net;
}

Dataset Origin() { return Dataset{Eigen::MatrixXd::Zero(1, 1), Eigen::VectorXd::Zero(1)}; }

TEST(EarlyStoppingTest, CountsFailuresSinceBestAndKeepsBestParams) {
  const Dataset validation = Origin();
  EarlyStopping early(&validation, 3);
  ASSERT_TRUE(early.has_validation());
  const std::vector<double> biases = {1.0, 0.5, 0.6, 0.5, 0.7, 0.4, 0.8, 0.9, 0.95};
  const std::vector<int> failures = {0, 0, 1, 1, 2, 0, 1, 2, 3};
  for (std::size_t e = 0; e < biases.size(); ++e) {
    early.Observe(static_cast<int>(e), NetWithBias(biases[e]), 10.0 - e, true);
    EXPECT_EQ(early.failures(), failures[e]) << "epoch " << e;
    EXPECT_EQ(early.validation_perf(), biases[e] * biases[e]);
  }
  EXPECT_TRUE(early.ShouldStop());
  EXPECT_EQ(early.best_epoch(), 5);
  EXPECT_EQ(early.best_params()[1], 0.4);
  EXPECT_EQ(early.best_validation_perf(), 0.4 * 0.4);
  EXPECT_EQ(early.best_train_perf(), 5.0);
}

TEST(EarlyStoppingTest, EqualValidationPerfIsNeitherImprovementNorFailure) {
  const Dataset validation = Origin();
  EarlyStopping early(&validation, 2);
  early.Observe(0, NetWithBias(0.5), 1.0, true);
  early.Observe(1, NetWithBias(0.5), 0.9, true);
  early.Observe(2, NetWithBias(-0.5), 0.8, true);
  EXPECT_EQ(early.failures(), 0);
  EXPECT_EQ(early.best_epoch(), 0);
}

TEST(EarlyStoppingTest, UnchangedParamsReuseValidationPerf) {
  const Dataset validation = Origin();
  EarlyStopping early(&validation, 6);
  early.Observe(0, NetWithBias(0.5), 1.0, true);
  early.Observe(1, NetWithBias(0.7), 1.0, true);
  EXPECT_EQ(early.failures(), 1);
  // A rejected step: same parameters, the stale perf is reused and, not
  // being the best, counts as another failure (MATLAB behaviour).
  early.Observe(2, NetWithBias(123.0), 1.0, false);
  EXPECT_EQ(early.validation_perf(), 0.7 * 0.7);
  EXPECT_EQ(early.failures(), 2);
}

TEST(EarlyStoppingTest, WithoutValidationTracksLowestTrainingPerf) {
  const Dataset empty{Eigen::MatrixXd(1, 0), Eigen::VectorXd(0)};
  for (const Dataset* validation : {static_cast<const Dataset*>(nullptr), &empty}) {
    EarlyStopping early(validation, 1);
    EXPECT_FALSE(early.has_validation());
    early.Observe(0, NetWithBias(1.0), 3.0, true);
    early.Observe(1, NetWithBias(2.0), 2.0, true);
    early.Observe(2, NetWithBias(3.0), 2.5, true);
    EXPECT_FALSE(early.ShouldStop());
    EXPECT_EQ(early.failures(), 0);
    EXPECT_EQ(early.best_epoch(), 1);
    EXPECT_EQ(early.best_params()[1], 2.0);
    EXPECT_EQ(early.best_validation_perf(), 0.0);
  }
}

}  // namespace
}  // namespace gyrocomp
