#include "core/train/traingdx.h"

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/nn/uniform_random.h"
#include "core/train/linear_fit.h"
#include "core/train/objective.h"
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

Network RandomNet(std::uint64_t seed) { return Network::CreateRandom({3, 5, 1}, seed).value(); }

// Every epoch report, with a copy of the parameters.
struct Recorded {
  std::vector<EpochReport> reports;
  std::vector<Eigen::VectorXd> params;
  TrainHooks Hooks() {
    TrainHooks hooks;
    hooks.on_epoch = [this](const EpochReport& r) {
      reports.push_back(r);
      params.push_back(*r.params);
    };
    return hooks;
  }
};

TEST(TrainGdxTest, DefaultsAreMatlabs) {
  const GdxOptions o;
  EXPECT_EQ(o.epochs, 1000);
  EXPECT_EQ(o.goal, 0.0);
  EXPECT_EQ(o.lr, 0.01);
  EXPECT_EQ(o.lr_inc, 1.05);
  EXPECT_EQ(o.lr_dec, 0.7);
  EXPECT_EQ(o.max_perf_inc, 1.04);
  EXPECT_EQ(o.mc, 0.9);
  EXPECT_EQ(o.min_grad, 1e-5);
  EXPECT_EQ(o.max_fail, 6);
  EXPECT_EQ(o.weight_decay, 0.0);
}

TEST(TrainGdxTest, FitsSmoothFunctionWellBeyondLinear) {
  const Dataset train = SmoothDataset(1000, 1);
  const Dataset test = SmoothDataset(500, 2);
  GYRO_ASSERT_OK_AND_ASSIGN(TrainerResult r, TrainGdx(RandomNet(1), train, nullptr, GdxOptions{}));
  EXPECT_EQ(r.stop_reason, StopReason::kMaxEpochs);
  EXPECT_EQ(r.epochs, 1000);
  EXPECT_FALSE(r.has_validation);
  // Measured 2.7e-4 (train) for this data and seed; the linear fit is 1.7e-2.
  EXPECT_LT(r.train_perf, 1e-3);
  EXPECT_LT(Perf(r.network, test, 0.0), 1e-3);
  GYRO_ASSERT_OK_AND_ASSIGN(Network linear, FitLinear(train));
  EXPECT_LT(r.train_perf, 0.1 * Perf(linear, train, 0.0));
  EXPECT_EQ(r.train_perf, Perf(r.network, train, 0.0));
}

TEST(TrainGdxTest, SameInputsGiveBitIdenticalResults) {
  const Dataset train = SmoothDataset(300, 3);
  const Dataset validation = SmoothDataset(100, 4);
  GdxOptions o;
  o.epochs = 200;
  Recorded first_run;
  Recorded second_run;
  GYRO_ASSERT_OK_AND_ASSIGN(TrainerResult a,
                            TrainGdx(RandomNet(5), train, &validation, o, first_run.Hooks()));
  GYRO_ASSERT_OK_AND_ASSIGN(TrainerResult b,
                            TrainGdx(RandomNet(5), train, &validation, o, second_run.Hooks()));
  EXPECT_EQ(a.network.params(), b.network.params());
  EXPECT_EQ(a.epochs, b.epochs);
  EXPECT_EQ(a.train_perf, b.train_perf);
  ASSERT_EQ(first_run.reports.size(), second_run.reports.size());
  for (std::size_t i = 0; i < first_run.reports.size(); ++i) {
    EXPECT_EQ(first_run.reports[i].train_perf, second_run.reports[i].train_perf);
    EXPECT_EQ(first_run.reports[i].learning_rate, second_run.reports[i].learning_rate);
  }
  GYRO_ASSERT_OK_AND_ASSIGN(TrainerResult c, TrainGdx(RandomNet(6), train, &validation, o));
  EXPECT_NE(a.network.params(), c.network.params());
}

TEST(TrainGdxTest, ReportsEveryEpochAndAdaptsLearningRateAsMatlab) {
  const Dataset train = SmoothDataset(200, 7);
  GdxOptions o;
  o.epochs = 300;
  o.lr = 0.5;  // large enough that some steps overshoot and are rejected
  Recorded rec;
  GYRO_ASSERT_OK_AND_ASSIGN(TrainerResult r,
                            TrainGdx(RandomNet(8), train, nullptr, o, rec.Hooks()));
  ASSERT_EQ(rec.reports.size(), 301u);
  int rejected = 0;
  for (std::size_t e = 1; e < rec.reports.size(); ++e) {
    const EpochReport& prev = rec.reports[e - 1];
    const EpochReport& cur = rec.reports[e];
    ASSERT_EQ(cur.epoch, static_cast<int>(e));
    if (!cur.step_accepted) {
      ++rejected;
      EXPECT_EQ(cur.learning_rate, prev.learning_rate * 0.7);
      EXPECT_EQ(rec.params[e], rec.params[e - 1]);
      EXPECT_EQ(cur.train_perf, prev.train_perf);
    } else {
      EXPECT_LE(cur.train_perf / prev.train_perf, 1.04);
      const double expected_lr =
          cur.train_perf < prev.train_perf ? prev.learning_rate * 1.05 : prev.learning_rate;
      EXPECT_EQ(cur.learning_rate, expected_lr);
    }
  }
  EXPECT_GT(rejected, 0);
  // Without validation the lowest training perf seen is returned.
  double lowest = rec.reports[0].train_perf;
  for (const EpochReport& report : rec.reports) lowest = std::min(lowest, report.train_perf);
  EXPECT_EQ(r.train_perf, lowest);
  EXPECT_EQ(r.network.params(), rec.params[r.best_epoch]);
}

// After a rejected step MATLAB drops the momentum: the next change is
// exactly lr * gX with gX = -gradient, not mc * dXprev + (1 - mc) lr gX.
TEST(TrainGdxTest, StepAfterRejectionHasNoMomentum) {
  const Dataset train = SmoothDataset(200, 9);
  GdxOptions o;
  o.epochs = 300;
  o.lr = 0.5;
  Recorded rec;
  ASSERT_TRUE(TrainGdx(RandomNet(10), train, nullptr, o, rec.Hooks()).ok());
  int checked_after_rejection = 0;
  int checked_with_momentum = 0;
  for (std::size_t e = 1; e + 1 < rec.reports.size(); ++e) {
    if (!rec.reports[e + 1].step_accepted) continue;
    Network at = RandomNet(10);
    at.set_params(rec.params[e]);
    Eigen::VectorXd gradient;
    PerfGradient(at, train, 0.0, &gradient);
    const Eigen::VectorXd plain = -rec.reports[e].learning_rate * gradient;
    const Eigen::VectorXd taken = rec.params[e + 1] - rec.params[e];
    const double mismatch = (taken - plain).norm() / plain.norm();
    if (!rec.reports[e].step_accepted) {
      EXPECT_LT(mismatch, 1e-12) << "step after the rejection at epoch " << e;
      ++checked_after_rejection;
    } else {
      // The previous step was taken: momentum is in play, the step differs.
      EXPECT_GT(mismatch, 1e-3) << "epoch " << e;
      ++checked_with_momentum;
    }
  }
  EXPECT_GT(checked_after_rejection, 0);
  EXPECT_GT(checked_with_momentum, 0);
  // The first step has no previous change either.
  Eigen::VectorXd gradient;
  PerfGradient(RandomNet(10), train, 0.0, &gradient);
  if (rec.reports[1].step_accepted) {
    EXPECT_LT(((rec.params[1] - rec.params[0]) + 0.5 * gradient).norm(),
              1e-12 * (0.5 * gradient).norm());
  }
}

TEST(TrainGdxTest, EarlyStoppingReturnsBestValidationWeights) {
  // Validation targets of the opposite sign: fitting the training set makes
  // the validation error grow, so validation stopping must trigger.
  const Dataset train = SmoothDataset(300, 11);
  const Dataset validation = SmoothDataset(100, 12, -1.0);
  Recorded rec;
  GYRO_ASSERT_OK_AND_ASSIGN(TrainerResult r,
                            TrainGdx(RandomNet(13), train, &validation, GdxOptions{}, rec.Hooks()));
  EXPECT_EQ(r.stop_reason, StopReason::kValidation);
  EXPECT_TRUE(r.has_validation);
  EXPECT_LT(r.epochs, 1000);
  EXPECT_GT(r.best_epoch, 0);  // measured: best at epoch 28, stop at 34
  EXPECT_GE(r.epochs, r.best_epoch + 6);
  EXPECT_EQ(rec.reports.back().validation_failures, 6);
  EXPECT_EQ(r.network.params(), rec.params[r.best_epoch]);
  EXPECT_EQ(r.validation_perf, rec.reports[r.best_epoch].validation_perf);
  for (const EpochReport& report : rec.reports) {
    EXPECT_GE(report.validation_perf, r.validation_perf);
  }
}

TEST(TrainGdxTest, StopsAtGoalMinGradAndEpochLimit) {
  const Dataset train = SmoothDataset(300, 14);
  GdxOptions goal;
  goal.goal = 0.02;
  GYRO_ASSERT_OK_AND_ASSIGN(TrainerResult g, TrainGdx(RandomNet(15), train, nullptr, goal));
  EXPECT_EQ(g.stop_reason, StopReason::kGoal);
  EXPECT_LE(g.train_perf, 0.02);
  EXPECT_LT(g.epochs, 1000);

  GdxOptions grad;
  grad.min_grad = 1e6;
  GYRO_ASSERT_OK_AND_ASSIGN(TrainerResult m, TrainGdx(RandomNet(15), train, nullptr, grad));
  EXPECT_EQ(m.stop_reason, StopReason::kMinGrad);
  EXPECT_EQ(m.epochs, 0);
  EXPECT_EQ(m.network.params(), RandomNet(15).params());

  GdxOptions few;
  few.epochs = 7;
  GYRO_ASSERT_OK_AND_ASSIGN(TrainerResult f, TrainGdx(RandomNet(15), train, nullptr, few));
  EXPECT_EQ(f.stop_reason, StopReason::kMaxEpochs);
  EXPECT_EQ(f.epochs, 7);
}

TEST(TrainGdxTest, CancelGivesCancelled) {
  const Dataset train = SmoothDataset(100, 16);
  int polls = 0;
  int epochs_seen = 0;
  TrainHooks hooks;
  hooks.cancelled = [&] { return ++polls > 5; };
  hooks.on_epoch = [&](const EpochReport&) { ++epochs_seen; };
  EXPECT_THAT(TrainGdx(RandomNet(17), train, nullptr, GdxOptions{}, hooks),
              StatusIs(absl::StatusCode::kCancelled));
  EXPECT_EQ(epochs_seen, 5);
}

TEST(TrainGdxTest, WeightDecayShrinksWeights) {
  const Dataset train = SmoothDataset(300, 18);
  GdxOptions plain;
  plain.epochs = 300;
  GdxOptions decayed = plain;
  decayed.weight_decay = 0.05;
  GYRO_ASSERT_OK_AND_ASSIGN(TrainerResult a, TrainGdx(RandomNet(19), train, nullptr, plain));
  GYRO_ASSERT_OK_AND_ASSIGN(TrainerResult b, TrainGdx(RandomNet(19), train, nullptr, decayed));
  EXPECT_LT(b.network.params().norm(), a.network.params().norm());
  EXPECT_EQ(b.train_perf, Perf(b.network, train, 0.05));
}

TEST(TrainGdxTest, RejectsBadOptions) {
  const Dataset train = SmoothDataset(50, 20);
  const auto bad = [&](auto mutate) {
    GdxOptions o;
    mutate(o);
    return TrainGdx(RandomNet(1), train, nullptr, o).status();
  };
  const auto kInvalid = absl::StatusCode::kInvalidArgument;
  EXPECT_THAT(bad([](GdxOptions& o) { o.epochs = -1; }), StatusIs(kInvalid));
  EXPECT_THAT(bad([](GdxOptions& o) { o.lr = -0.1; }), StatusIs(kInvalid));
  EXPECT_THAT(bad([](GdxOptions& o) { o.lr_inc = 0.9; }), StatusIs(kInvalid));
  EXPECT_THAT(bad([](GdxOptions& o) { o.lr_dec = 1.5; }), StatusIs(kInvalid));
  EXPECT_THAT(bad([](GdxOptions& o) { o.max_perf_inc = 0.5; }), StatusIs(kInvalid));
  EXPECT_THAT(bad([](GdxOptions& o) { o.mc = 1.1; }), StatusIs(kInvalid));
  EXPECT_THAT(bad([](GdxOptions& o) { o.mc = std::nan(""); }), StatusIs(kInvalid));
  EXPECT_THAT(bad([](GdxOptions& o) { o.min_grad = -1; }), StatusIs(kInvalid));
  EXPECT_THAT(bad([](GdxOptions& o) { o.goal = -1; }), StatusIs(kInvalid));
  EXPECT_THAT(bad([](GdxOptions& o) { o.max_fail = 0; }), StatusIs(kInvalid));
  EXPECT_THAT(bad([](GdxOptions& o) { o.weight_decay = -1; }), StatusIs(kInvalid));
}

TEST(TrainGdxTest, RejectsBadShapes) {
  const Dataset train = SmoothDataset(50, 21);
  const auto kInvalid = absl::StatusCode::kInvalidArgument;
  const Dataset two_inputs{Eigen::MatrixXd::Zero(2, 10), Eigen::VectorXd::Zero(10)};
  EXPECT_THAT(TrainGdx(RandomNet(1), two_inputs, nullptr, {}), StatusIs(kInvalid));
  EXPECT_THAT(TrainGdx(RandomNet(1), train, &two_inputs, {}), StatusIs(kInvalid));
  const Dataset ragged{Eigen::MatrixXd::Zero(3, 10), Eigen::VectorXd::Zero(9)};
  EXPECT_THAT(TrainGdx(RandomNet(1), ragged, nullptr, {}), StatusIs(kInvalid));
  const Dataset empty{Eigen::MatrixXd(3, 0), Eigen::VectorXd(0)};
  EXPECT_THAT(TrainGdx(RandomNet(1), empty, nullptr, {}), StatusIs(kInvalid));
  const Network two_outputs = Network::CreateRandom({3, 4, 2}, 1).value();
  EXPECT_THAT(TrainGdx(two_outputs, train, nullptr, {}), StatusIs(kInvalid));
  // An empty validation set means no validation.
  GdxOptions o;
  o.epochs = 3;
  GYRO_ASSERT_OK_AND_ASSIGN(TrainerResult r, TrainGdx(RandomNet(1), train, &empty, o));
  EXPECT_FALSE(r.has_validation);
}

}  // namespace
}  // namespace gyrocomp
