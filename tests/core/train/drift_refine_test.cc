#include "core/train/drift_refine.h"

#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/data/normaliser.h"
#include "core/train/drift_objective.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "sim/simulator.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::StatusIs;

// Short simulated records (start-up and current steps) and their drift data.
std::vector<Record> Records() {
  std::vector<Record> out;
  sim::SimOptions o;
  o.duration_s = 800;
  for (sim::Scenario s : {sim::Scenario::kStartup, sim::Scenario::kCurrentStep}) {
    out.push_back(sim::Simulate("DILAG-1001", s, 3, o).value().record);
  }
  return out;
}

std::vector<DriftRecord> DriftData(double exponent = 1.0) {
  const std::vector<Record> records = Records();
  return MakeDriftRecords(records, Normaliser::Fit(records).value(), exponent);
}

// net with parameter k moved by +h and by -h (central differences).
std::pair<Network, Network> Nudged(const Network& net, int k, double h) {
  std::pair<Network, Network> out{net, net};
  Eigen::VectorXd q = net.params();
  q[k] += h;
  out.first.set_params(q);
  q[k] -= 2 * h;
  out.second.set_params(q);
  return out;
}

Network Net(std::uint64_t seed) {
  Network net = Network::CreateRandom({3, 4, 1}, seed).value();
  net.set_params(0.01 * net.params());  // small steps: the drift stays in range
  return net;
}

TEST(DriftRecordsTest, ShapesAndWeights) {
  const std::vector<Record> records = Records();
  const Normaliser norm = Normaliser::Fit(records).value();
  for (double alpha : {0.0, 0.25, 1.0}) {
    const std::vector<DriftRecord> d = MakeDriftRecords(records, norm, alpha);
    ASSERT_EQ(d.size(), 2u);
    for (std::size_t r = 0; r < d.size(); ++r) {
      const double n = static_cast<double>(records[r].size());
      EXPECT_EQ(d[r].bias.size(), static_cast<Eigen::Index>(records[r].size()));
      EXPECT_EQ(d[r].x.rows(), 3);
      EXPECT_EQ(d[r].x.cols(), d[r].bias.size() - 2);
      EXPECT_EQ(d[r].still.row(0), d[r].x.row(0));
      EXPECT_EQ(d[r].still.bottomRows(2).squaredNorm(), 0.0);
      const double variance = CentredEnergy(d[r].bias) / n;
      EXPECT_NEAR(d[r].weight, std::pow(variance, -alpha) / n, 1e-12 * d[r].weight);
    }
  }
}

TEST(DriftObjectiveTest, ZeroNetworkLeavesRatioOne) {
  Network zero = Net(1);
  zero.set_params(Eigen::VectorXd::Zero(zero.num_params()));
  const DriftSpread s = EvaluateDrift(zero, DriftData(), /*anchored=*/false);
  EXPECT_GT(s.raw, 0.0);
  EXPECT_DOUBLE_EQ(s.Ratio(), 1.0);
}

// The gradient of the residual energy is 2 G'We: checks the time-cumulated,
// centred Jacobian against central differences, plain and anchored.
TEST(DriftObjectiveTest, JacobianMatchesFiniteDifferences) {
  const std::vector<DriftRecord> data = DriftData(0.25);
  for (bool anchored : {false, true}) {
    const Network net = Net(7);
    Eigen::MatrixXd gtg;
    Eigen::VectorXd gte;
    DriftNormalSystem(net, data, anchored, &gtg, &gte);
    ASSERT_EQ(gte.size(), net.num_params());
    EXPECT_TRUE(gtg.isApprox(gtg.transpose()));
    const double scale = 2.0 * gte.cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 0.0);
    for (int j = 0; j < net.num_params(); ++j) {
      const double h = 1e-6;
      const auto [plus, minus] = Nudged(net, j, h);
      const double numeric = (EvaluateDrift(plus, data, anchored).residual -
                              EvaluateDrift(minus, data, anchored).residual) /
                             (2 * h);
      EXPECT_NEAR(2.0 * gte[j], numeric, 1e-5 * scale)
          << "parameter " << j << (anchored ? " anchored" : "");
    }
  }
}

// G'WG is the Gauss-Newton matrix of the centred residuals: J'WJ with J
// their central-difference Jacobian.
TEST(DriftObjectiveTest, NormalMatrixIsGaussNewtonOfTheResiduals) {
  const std::vector<DriftRecord> data = DriftData(0.25);
  const Network net = Net(11);
  Eigen::MatrixXd gtg;
  Eigen::VectorXd gte;
  DriftNormalSystem(net, data, /*anchored=*/true, &gtg, &gte);
  const int p = net.num_params();
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(p, p);
  for (const DriftRecord& r : data) {
    Eigen::MatrixXd j(r.bias.size(), p);
    for (int k = 0; k < p; ++k) {
      const double h = 1e-6;
      const auto [plus, minus] = Nudged(net, k, h);
      j.col(k) = (CentredResidual(plus, r, true) - CentredResidual(minus, r, true)) / (2 * h);
    }
    expected += r.weight * j.transpose() * j;
  }
  EXPECT_LT((gtg - expected).cwiseAbs().maxCoeff(), 1e-6 * expected.cwiseAbs().maxCoeff());
}

TEST(RefineOnDriftTest, LowersTrainingRatioAndIsDeterministic) {
  const std::vector<DriftRecord> data = DriftData();
  const Network start = Net(3);
  DriftRefineOptions o;
  o.epochs = 20;
  const double before = EvaluateDrift(start, data, false).Ratio();
  const DriftRefineResult a = RefineOnDrift(start, data, {}, o).value();
  const DriftRefineResult b = RefineOnDrift(start, data, {}, o).value();
  EXPECT_LT(a.train_ratio, 0.8 * before);
  EXPECT_DOUBLE_EQ(a.train_ratio, EvaluateDrift(a.network, data, false).Ratio());
  EXPECT_EQ(a.network.params(), b.network.params());
  EXPECT_GT(a.epochs, 0);
}

TEST(RefineOnDriftTest, HeldOutRecordsSelectTheReturnedNetwork) {
  std::vector<DriftRecord> data = DriftData();
  const std::vector<DriftRecord> held = {data.back()};
  data.pop_back();
  DriftRefineOptions o;
  o.epochs = 30;
  std::vector<double> held_ratios;
  const DriftRefineResult r = RefineOnDrift(Net(5), data, held, o, [&](int, double, double h) {
                                held_ratios.push_back(h);
                              }).value();
  ASSERT_FALSE(held_ratios.empty());
  double best = held_ratios[0];
  for (double h : held_ratios) best = std::min(best, h);
  EXPECT_DOUBLE_EQ(r.held_out_ratio, best);
  EXPECT_DOUBLE_EQ(r.held_out_ratio, EvaluateDrift(r.network, held, false).Ratio());
}

TEST(RefineOnDriftTest, RejectsEmptyAndMismatchedAndHonoursCancel) {
  const Network net = Net(1);
  EXPECT_THAT(RefineOnDrift(net, {}, {}, {}), StatusIs(absl::StatusCode::kInvalidArgument));
  std::vector<DriftRecord> bad = DriftData();
  bad[0].bias.conservativeResize(bad[0].bias.size() - 1);
  EXPECT_THAT(RefineOnDrift(net, bad, {}, {}), StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(RefineOnDrift(net, DriftData(), {}, {}, {}, [] { return true; }),
              StatusIs(absl::StatusCode::kCancelled));
}

}  // namespace
}  // namespace gyrocomp
