#include "core/train/linear_fit.h"

#include <cmath>
#include <cstdint>

#include "Eigen/Cholesky"
#include "core/nn/uniform_random.h"
#include "core/train/objective.h"
#include "gtest/gtest.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::StatusIs;

Dataset LinearDataset(Eigen::Index n, std::uint64_t seed, double noise) {
  SplitMix64 random(seed);
  Dataset d{Eigen::MatrixXd(3, n), Eigen::VectorXd(n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) d.x(k, i) = random.NextSymmetricUnit();
    d.y[i] = 1.5 * d.x(0, i) - 2.0 * d.x(1, i) + 0.25 * d.x(2, i) - 0.75 +
             noise * random.NextSymmetricUnit();
  }
  return d;
}

TEST(LinearFitTest, RecoversExactCoefficients) {
  GYRO_ASSERT_OK_AND_ASSIGN(Network net, FitLinear(LinearDataset(500, 1, 0.0)));
  ASSERT_EQ(net.layer_sizes(), (std::vector<int>{3, 1}));
  Eigen::VectorXd expected(4);
  expected << 1.5, -2.0, 0.25, -0.75;
  EXPECT_LT((net.params() - expected).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(LinearFitTest, MatchesNormalEquationsOnNoisyData) {
  const Dataset data = LinearDataset(2000, 2, 0.3);
  GYRO_ASSERT_OK_AND_ASSIGN(Network net, FitLinear(data));
  Eigen::MatrixXd a(2000, 4);
  a.leftCols(3) = data.x.transpose();
  a.col(3).setOnes();
  const Eigen::VectorXd normal = (a.transpose() * a).ldlt().solve(a.transpose() * data.y);
  EXPECT_LT((net.params() - normal).norm(), 1e-10);
  // Least squares: the residual is orthogonal to every column.
  const Eigen::VectorXd residual = net.ForwardBatch(data.x) - data.y;
  EXPECT_LT((a.transpose() * residual).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(LinearFitTest, RidgeShrinksAndMinimisesThePenalisedObjective) {
  const Dataset data = LinearDataset(200, 3, 0.1);
  GYRO_ASSERT_OK_AND_ASSIGN(Network plain, FitLinear(data));
  GYRO_ASSERT_OK_AND_ASSIGN(Network ridge, FitLinear(data, 0.5));
  EXPECT_LT(ridge.params().norm(), plain.params().norm());
  // Stationary point of perf = mse + 0.5 |p|^2 / 4.
  Eigen::VectorXd gradient;
  PerfGradient(ridge, data, 0.5, &gradient);
  EXPECT_LT(gradient.norm(), 1e-12);
}

TEST(LinearFitTest, RejectsCollinearInputsTooFewSamplesAndBadDecay) {
  Dataset collinear = LinearDataset(100, 4, 0.0);
  collinear.x.row(2) = 2.0 * collinear.x.row(0);
  EXPECT_THAT(FitLinear(collinear), StatusIs(absl::StatusCode::kInvalidArgument));
  Dataset constant = LinearDataset(100, 5, 0.0);
  constant.x.row(1).setConstant(0.5);  // collinear with the bias column
  EXPECT_THAT(FitLinear(constant), StatusIs(absl::StatusCode::kInvalidArgument));
  // The ridge makes the same problem well posed.
  EXPECT_TRUE(FitLinear(constant, 1e-3).ok());
  EXPECT_THAT(FitLinear(LinearDataset(3, 6, 0.0)), StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(FitLinear(LinearDataset(10, 7, 0.0), -1.0),
              StatusIs(absl::StatusCode::kInvalidArgument));
  const Dataset ragged{Eigen::MatrixXd::Zero(3, 10), Eigen::VectorXd::Zero(9)};
  EXPECT_THAT(FitLinear(ragged), StatusIs(absl::StatusCode::kInvalidArgument));
}

TEST(LinearFitTest, TrainLinearReportsLikeTheIterativeTrainers) {
  const Dataset train = LinearDataset(300, 8, 0.2);
  const Dataset validation = LinearDataset(100, 9, 0.2);
  GYRO_ASSERT_OK_AND_ASSIGN(TrainerResult r, TrainLinear(train, &validation));
  EXPECT_EQ(r.stop_reason, StopReason::kClosedForm);
  EXPECT_EQ(StopReasonName(r.stop_reason), "closed_form");
  EXPECT_EQ(r.epochs, 0);
  EXPECT_TRUE(r.has_validation);
  EXPECT_EQ(r.train_perf, Perf(r.network, train, 0.0));
  EXPECT_EQ(r.validation_perf, Perf(r.network, validation, 0.0));
  // Uniform noise of half-width 0.2 has variance 0.04 / 3.
  EXPECT_NEAR(r.train_perf, 0.04 / 3.0, 0.003);
  EXPECT_LT(r.gradient_norm, 1e-12);
  const Dataset two_inputs{Eigen::MatrixXd::Zero(2, 10), Eigen::VectorXd::Zero(10)};
  EXPECT_THAT(TrainLinear(train, &two_inputs), StatusIs(absl::StatusCode::kInvalidArgument));
}

}  // namespace
}  // namespace gyrocomp
