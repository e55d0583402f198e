#include "core/train/trainlm.h"

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/nn/uniform_random.h"
#include "core/train/linear_fit.h"
#include "core/train/objective.h"
#include "core/train/traingdx.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::StatusIs;

// y = 0.5 sin(2 x1) + 0.3 x2 x3 (times `sign`) on x ~ U(-1, 1)^3.
Dataset SmoothDataset(Eigen::Index n, std::uint64_t seed, double sign = 1.0) {
  SplitMix64 random(seed);
  Dataset d{Eigen::MatrixXd(3, n), Eigen::VectorXd(n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) d.x(k, i) = random.NextSymmetricUnit();
    d.y[i] = sign * (0.5 * std::sin(2.0 * d.x(0, i)) + 0.3 * d.x(1, i) * d.x(2, i));
  }
  return d;
}

Network RandomNet(std::uint64_t seed, std::vector<int> shape = {3, 5, 1}) {
  return Network::CreateRandom(std::move(shape), seed).value();
}

TEST(TrainLmTest, DefaultsAreMatlabs) {
  const LmOptions o;
  EXPECT_EQ(o.epochs, 1000);
  EXPECT_EQ(o.goal, 0.0);
  EXPECT_EQ(o.min_grad, 1e-7);
  EXPECT_EQ(o.max_fail, 6);
  EXPECT_EQ(o.mu, 0.001);
  EXPECT_EQ(o.mu_dec, 0.1);
  EXPECT_EQ(o.mu_inc, 10.0);
  EXPECT_EQ(o.mu_max, 1e10);
  EXPECT_EQ(o.weight_decay, 0.0);
}

TEST(TrainLmTest, FitsSmoothFunctionFarBetterThanGdx) {
  const Dataset train = SmoothDataset(1000, 1);
  const Dataset test = SmoothDataset(500, 2);
  LmOptions o;
  o.epochs = 200;
  GYRO_ASSERT_OK_AND_ASSIGN(TrainerResult r, TrainLm(RandomNet(1), train, nullptr, o));
  // Measured 4.2e-6 after 200 epochs; traingdx reaches 2.7e-4 in 1000.
  EXPECT_LT(r.train_perf, 2e-5);
  EXPECT_LT(Perf(r.network, test, 0.0), 5e-5);
  EXPECT_EQ(r.train_perf, Perf(r.network, train, 0.0));
  GYRO_ASSERT_OK_AND_ASSIGN(TrainerResult gdx,
                            TrainGdx(RandomNet(1), train, nullptr, GdxOptions{}));
  EXPECT_LT(r.train_perf, 0.1 * gdx.train_perf);
}

TEST(TrainLmTest, TwoHiddenLayersTrainToo) {
  const Dataset train = SmoothDataset(500, 3);
  LmOptions o;
  o.epochs = 100;
  GYRO_ASSERT_OK_AND_ASSIGN(TrainerResult r,
                            TrainLm(RandomNet(4, {3, 2, 3, 1}), train, nullptr, o));
  // Measured 2.5e-3 (a 2-unit first layer limits the fit); linear: 1.5e-2.
  EXPECT_LT(r.train_perf, 4e-3);
  GYRO_ASSERT_OK_AND_ASSIGN(Network linear, FitLinear(train));
  EXPECT_LT(r.train_perf, 0.3 * Perf(linear, train, 0.0));
}

TEST(TrainLmTest, PerfNeverIncreasesAndMuFollowsMatlabRule) {
  const Dataset train = SmoothDataset(300, 5);
  LmOptions o;
  o.epochs = 60;
  std::vector<EpochReport> reports;
  TrainHooks hooks;
  hooks.on_epoch = [&](const EpochReport& r) { reports.push_back(r); };
  GYRO_ASSERT_OK_AND_ASSIGN(TrainerResult r, TrainLm(RandomNet(6), train, nullptr, o, hooks));
  ASSERT_EQ(reports.size(), static_cast<std::size_t>(r.epochs) + 1);
  EXPECT_EQ(reports[0].mu, 0.001);
  for (std::size_t e = 1; e < reports.size(); ++e) {
    ASSERT_TRUE(reports[e].step_accepted) << e;
    EXPECT_LT(reports[e].train_perf, reports[e - 1].train_perf);
    // mu_new = max(mu_old * 10^k * 0.1, 1e-20) for some k >= 0 failed trials.
    const double ratio = reports[e].mu / reports[e - 1].mu;
    const double k = std::log10(ratio) + 1.0;
    EXPECT_TRUE(reports[e].mu == 1e-20 || std::fabs(k - std::round(k)) < 1e-9)
        << "epoch " << e << " mu " << reports[e].mu;
    EXPECT_GE(std::round(k), 0.0);
  }
  EXPECT_EQ(r.best_epoch, r.epochs);  // perf is monotone, the last is best
}

TEST(TrainLmTest, SameInputsGiveBitIdenticalResults) {
  const Dataset train = SmoothDataset(300, 7);
  const Dataset validation = SmoothDataset(100, 8);
  LmOptions o;
  o.epochs = 40;
  GYRO_ASSERT_OK_AND_ASSIGN(TrainerResult a, TrainLm(RandomNet(9), train, &validation, o));
  GYRO_ASSERT_OK_AND_ASSIGN(TrainerResult b, TrainLm(RandomNet(9), train, &validation, o));
  EXPECT_EQ(a.network.params(), b.network.params());
  EXPECT_EQ(a.epochs, b.epochs);
  EXPECT_EQ(a.validation_perf, b.validation_perf);
}

TEST(TrainLmTest, EarlyStoppingReturnsBestValidationWeights) {
  const Dataset train = SmoothDataset(300, 10);
  const Dataset validation = SmoothDataset(100, 11, -1.0);
  std::vector<EpochReport> reports;
  std::vector<Eigen::VectorXd> params;
  TrainHooks hooks;
  hooks.on_epoch = [&](const EpochReport& r) {
    reports.push_back(r);
    params.push_back(*r.params);
  };
  GYRO_ASSERT_OK_AND_ASSIGN(TrainerResult r,
                            TrainLm(RandomNet(12), train, &validation, LmOptions{}, hooks));
  EXPECT_EQ(r.stop_reason, StopReason::kValidation);
  EXPECT_EQ(reports.back().validation_failures, 6);
  EXPECT_GT(r.best_epoch, 0);  // measured: best at epoch 2, stop at 8
  EXPECT_GE(r.epochs, r.best_epoch + 6);
  EXPECT_EQ(r.network.params(), params[r.best_epoch]);
  EXPECT_EQ(r.validation_perf, reports[r.best_epoch].validation_perf);
  EXPECT_EQ(r.epochs, static_cast<int>(reports.size()) - 1);
}

TEST(TrainLmTest, StopsAtGoalMinGradMaxMuAndEpochLimit) {
  const Dataset train = SmoothDataset(300, 13);
  LmOptions goal;
  goal.goal = 1e-3;
  GYRO_ASSERT_OK_AND_ASSIGN(TrainerResult g, TrainLm(RandomNet(14), train, nullptr, goal));
  EXPECT_EQ(g.stop_reason, StopReason::kGoal);
  EXPECT_LE(g.train_perf, 1e-3);

  LmOptions grad;
  grad.min_grad = 1e6;
  GYRO_ASSERT_OK_AND_ASSIGN(TrainerResult m, TrainLm(RandomNet(14), train, nullptr, grad));
  EXPECT_EQ(m.stop_reason, StopReason::kMinGrad);
  EXPECT_EQ(m.epochs, 0);

  LmOptions mu;
  mu.mu = 1.0;
  mu.mu_max = 1.0;  // mu >= mu_max at the first check
  GYRO_ASSERT_OK_AND_ASSIGN(TrainerResult x, TrainLm(RandomNet(14), train, nullptr, mu));
  EXPECT_EQ(x.stop_reason, StopReason::kMaxMu);
  EXPECT_EQ(x.epochs, 0);

  LmOptions few;
  few.epochs = 3;
  GYRO_ASSERT_OK_AND_ASSIGN(TrainerResult f, TrainLm(RandomNet(14), train, nullptr, few));
  EXPECT_EQ(f.stop_reason, StopReason::kMaxEpochs);
  EXPECT_EQ(f.epochs, 3);
}

TEST(TrainLmTest, NoImprovingStepRaisesMuPastMaxAndStops) {
  // A linear network on a nearly linear target: LM reaches the least-squares
  // optimum within a few epochs, after which no step lowers perf, mu grows
  // past mu_max and training stops there.
  SplitMix64 random(15);
  Dataset train{Eigen::MatrixXd(3, 50), Eigen::VectorXd(50)};
  for (int i = 0; i < 50; ++i) {
    for (int k = 0; k < 3; ++k) train.x(k, i) = random.NextSymmetricUnit();
    train.y[i] =
        0.5 * train.x(0, i) - 0.25 * train.x(1, i) + 0.125 + 1e-3 * std::sin(7.0 * train.x(2, i));
  }
  LmOptions o;
  o.min_grad = 0.0;
  o.mu_max = 1e3;
  GYRO_ASSERT_OK_AND_ASSIGN(TrainerResult r,
                            TrainLm(Network::Create({3, 1}).value(), train, nullptr, o));
  EXPECT_EQ(r.stop_reason, StopReason::kMaxMu);
  EXPECT_LT(r.epochs, 1000);
  GYRO_ASSERT_OK_AND_ASSIGN(Network exact, FitLinear(train));
  const double optimum = Perf(exact, train, 0.0);
  EXPECT_NEAR(r.train_perf, optimum, 1e-12 * optimum);
}

TEST(TrainLmTest, CancelGivesCancelled) {
  const Dataset train = SmoothDataset(100, 16);
  int polls = 0;
  TrainHooks hooks;
  hooks.cancelled = [&] { return ++polls > 2; };
  EXPECT_THAT(TrainLm(RandomNet(17), train, nullptr, LmOptions{}, hooks),
              StatusIs(absl::StatusCode::kCancelled));
  EXPECT_EQ(polls, 3);
}

TEST(TrainLmTest, WeightDecayShrinksWeightsAndIsPartOfPerf) {
  const Dataset train = SmoothDataset(300, 18);
  LmOptions plain;
  plain.epochs = 50;
  LmOptions decayed = plain;
  decayed.weight_decay = 0.01;
  GYRO_ASSERT_OK_AND_ASSIGN(TrainerResult a, TrainLm(RandomNet(19), train, nullptr, plain));
  GYRO_ASSERT_OK_AND_ASSIGN(TrainerResult b, TrainLm(RandomNet(19), train, nullptr, decayed));
  EXPECT_LT(b.network.params().norm(), a.network.params().norm());
  EXPECT_EQ(b.train_perf, Perf(b.network, train, 0.01));
}

TEST(TrainLmTest, RejectsBadOptionsAndShapes) {
  const Dataset train = SmoothDataset(50, 20);
  const auto bad = [&](auto mutate) {
    LmOptions o;
    mutate(o);
    return TrainLm(RandomNet(1), train, nullptr, o).status();
  };
  const auto kInvalid = absl::StatusCode::kInvalidArgument;
  EXPECT_THAT(bad([](LmOptions& o) { o.epochs = -1; }), StatusIs(kInvalid));
  EXPECT_THAT(bad([](LmOptions& o) { o.mu = 0.0; }), StatusIs(kInvalid));
  EXPECT_THAT(bad([](LmOptions& o) { o.mu_dec = 0.0; }), StatusIs(kInvalid));
  EXPECT_THAT(bad([](LmOptions& o) { o.mu_inc = 1.0; }), StatusIs(kInvalid));
  EXPECT_THAT(bad([](LmOptions& o) { o.mu_max = -1.0; }), StatusIs(kInvalid));
  EXPECT_THAT(bad([](LmOptions& o) { o.min_grad = -1.0; }), StatusIs(kInvalid));
  EXPECT_THAT(bad([](LmOptions& o) { o.goal = std::nan(""); }), StatusIs(kInvalid));
  EXPECT_THAT(bad([](LmOptions& o) { o.max_fail = 0; }), StatusIs(kInvalid));
  EXPECT_THAT(bad([](LmOptions& o) { o.weight_decay = -0.5; }), StatusIs(kInvalid));
  const Dataset two_inputs{Eigen::MatrixXd::Zero(2, 10), Eigen::VectorXd::Zero(10)};
  EXPECT_THAT(TrainLm(RandomNet(1), two_inputs, nullptr, {}), StatusIs(kInvalid));
  EXPECT_THAT(TrainLm(RandomNet(1), train, &two_inputs, {}), StatusIs(kInvalid));
  EXPECT_THAT(TrainLm(RandomNet(1, {3, 4, 2}), train, nullptr, {}), StatusIs(kInvalid));
}

}  // namespace
}  // namespace gyrocomp
