#include "core/train/output_error_start.h"

#include <cmath>
#include <cstdint>
#include <vector>

#include "Eigen/Core"
#include "Eigen/QR"
#include "core/data/features.h"
#include "core/nn/activation.h"
#include "gtest/gtest.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::StatusIs;

constexpr int kHidden = 6;
const std::vector<int> kShape = {kNumFeatures, kHidden, 1};

// A record of n samples with smooth, record-specific features (levels in
// [0, 1], differences of a few 1e-3 with a little noise) and a bias that is
// a smooth function of them plus noise: a solve has something to fit and
// a full-rank basis.
DriftRecord MakeRecord(int n, std::uint64_t seed, double weight) {
  DriftRecord r;
  r.x.resize(kNumFeatures, n - kFirstFeatureSample);
  r.bias.resize(n);
  std::uint64_t state = seed * 0x9E3779B97F4A7C15ull + 1;
  const auto noise = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * 0x1p-53 - 0.5;
  };
  const double phase = 0.7 * static_cast<double>(seed);
  double level = 0.5 + 0.3 * std::sin(phase);
  double last_d = 0.0;
  for (int t = 0; t < n; ++t) {
    const double next = 0.5 + 0.4 * std::sin(phase + 0.02 * t) + 1e-4 * noise();
    const double d = next - level;
    level = next;
    r.bias[t] = 0.3 * level * level - 0.2 * level + 0.01 * std::sin(0.05 * t) + 2e-3 * noise();
    if (t >= kFirstFeatureSample) {
      r.x(0, t - kFirstFeatureSample) = level;
      r.x(1, t - kFirstFeatureSample) = d;
      r.x(2, t - kFirstFeatureSample) = d - last_d;
    }
    last_d = d;
  }
  r.still = r.x;
  r.still.bottomRows(2).setZero();
  r.weight = weight;
  return r;
}

std::vector<DriftRecord> MakeRecords() {
  return {MakeRecord(300, 1, 1.0 / 300), MakeRecord(260, 2, 1.0 / 260),
          MakeRecord(340, 3, 2.0 / 340), MakeRecord(280, 4, 0.5 / 280)};
}

// Last hidden activations of a {3, H, 1} network, from its flat parameters
// (W1 H x 3 column-major, b1, W2, b2: core/nn/network.h).
Eigen::MatrixXd Hidden(const Network& net, const Eigen::MatrixXd& x) {
  const Eigen::VectorXd& p = net.params();
  const Eigen::Map<const Eigen::MatrixXd> w(p.data(), kHidden, kNumFeatures);
  const Eigen::Map<const Eigen::VectorXd> b(p.data() + kHidden * kNumFeatures, kHidden);
  Eigen::MatrixXd z = w * x;
  z.colwise() += b;
  return z.unaryExpr([](double v) { return Tanh(v); });
}

// The header's S_r, written out densely: row t sums [φ(x_k), 1] over the
// samples k = 2..t, then the mode basis; every column centred.
Eigen::MatrixXd DenseBasis(const Network& net, const DriftRecord& r) {
  const Eigen::MatrixXd phi = Hidden(net, r.x);
  const Eigen::Index n = r.bias.size();
  const Eigen::Index modes = r.mode_basis.cols();
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(n, kHidden + 1 + modes);
  for (Eigen::Index t = kFirstFeatureSample; t < n; ++t) {
    s.row(t).head(kHidden) =
        s.row(t - 1).head(kHidden) + phi.col(t - kFirstFeatureSample).transpose();
    s(t, kHidden) = s(t - 1, kHidden) + 1.0;
  }
  if (modes > 0) s.rightCols(modes) = r.mode_basis;
  for (Eigen::Index c = 0; c < s.cols(); ++c) s.col(c).array() -= s.col(c).mean();
  return s;
}

// The ridge-regularised least-squares problem of the header over `use`
// (indices into records), solved as one stacked, augmented system by
// column-pivoting QR: [sqrt(w_r) S_r ; sqrt(λ)] θ = [sqrt(w_r) C b̄_r ; 0].
// `ridge_from` gives the records whose normal matrix sets λ (the header's
// mean-diagonal rule, per block of network and mode columns).
Eigen::VectorXd DenseSolve(const Network& net, const std::vector<DriftRecord>& records,
                           const std::vector<int>& use, const std::vector<int>& ridge_from,
                           double ridge) {
  const Eigen::Index k = kHidden + 1 + records.front().mode_basis.cols();
  Eigen::VectorXd diag = Eigen::VectorXd::Zero(k);
  for (const int q : ridge_from) {
    const Eigen::MatrixXd s = DenseBasis(net, records[q]);
    diag += records[q].weight * s.colwise().squaredNorm().transpose();
  }
  Eigen::VectorXd lambda(k);
  lambda.head(kHidden + 1).setConstant(ridge * diag.head(kHidden + 1).mean());
  if (k > kHidden + 1) {
    lambda.tail(k - kHidden - 1).setConstant(ridge * diag.tail(k - kHidden - 1).mean());
  }
  Eigen::Index rows = k;
  for (const int q : use) rows += records[q].bias.size();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(rows, k);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(rows);
  Eigen::Index row = 0;
  for (const int q : use) {
    const DriftRecord& r = records[q];
    const Eigen::Index n = r.bias.size();
    const double sw = std::sqrt(r.weight);
    a.middleRows(row, n) = sw * DenseBasis(net, r);
    y.segment(row, n) = sw * (r.bias.array() - r.bias.mean()).matrix();
    row += n;
  }
  a.bottomRows(k).diagonal() = lambda.cwiseSqrt();
  return a.colPivHouseholderQr().solve(y);
}

double Objective(const Network& net, const std::vector<DriftRecord>& records,
                 const Eigen::VectorXd& theta) {
  double f = 0.0;
  for (const DriftRecord& r : records) {
    const Eigen::VectorXd e =
        (r.bias.array() - r.bias.mean()).matrix() - DenseBasis(net, r) * theta;
    f += r.weight * e.squaredNorm();
  }
  return f;
}

Eigen::VectorXd OutputLayer(const Network& net) {
  const Eigen::VectorXd& p = net.params();
  return p.tail(kHidden + 1);  // W2 then b2
}

TEST(StartOutputErrorTest, OutputLayerIsTheDenseLeastSquaresSolution) {
  const std::vector<DriftRecord> records = MakeRecords();
  OutputErrorOptions o;
  o.second_difference_gain = 1.0;
  auto member = StartOutputError(kShape, records, o, 7);
  ASSERT_TRUE(member.ok()) << member.status();
  const Eigen::VectorXd theta = OutputLayer(member->network);
  const Eigen::VectorXd reference =
      DenseSolve(member->network, records, {0, 1, 2, 3}, {0, 1, 2, 3}, o.ridge);
  // Same problem, another factorisation: the predicted drifts agree to
  // rounding, and so does the (regularised) objective.
  for (const DriftRecord& r : records) {
    const Eigen::MatrixXd s = DenseBasis(member->network, r);
    EXPECT_LT((s * theta - s * reference).lpNorm<Eigen::Infinity>(), 1e-8);
  }
  const double f = Objective(member->network, records, theta);
  const double f_ref = Objective(member->network, records, reference);
  EXPECT_NEAR(f, f_ref, 1e-9 * f_ref);
  // And it is a minimum: no small step in any output weight lowers the
  // unregularised objective by more than the ridge allows.
  for (Eigen::Index j = 0; j < theta.size(); ++j) {
    for (const double step : {-1e-3, 1e-3}) {
      Eigen::VectorXd moved = theta;
      moved[j] += step * (std::fabs(theta[j]) + 1e-3);
      EXPECT_GE(Objective(member->network, records, moved), f * (1.0 - 1e-6)) << "weight " << j;
    }
  }
}

TEST(StartOutputErrorTest, LeaveOneRecordOutEqualsAnExplicitRefit) {
  const std::vector<DriftRecord> records = MakeRecords();
  OutputErrorOptions o;
  o.ridge = 0.0;  // then the held-out solve is exactly a refit on the others
  auto member = StartOutputError(kShape, records, o, 11);
  ASSERT_TRUE(member.ok()) << member.status();
  ASSERT_EQ(member->held_out_drift.size(), records.size());
  for (int q = 0; q < static_cast<int>(records.size()); ++q) {
    std::vector<int> others;
    for (int r = 0; r < static_cast<int>(records.size()); ++r) {
      if (r != q) others.push_back(r);
    }
    const Eigen::VectorXd refit = DenseSolve(member->network, records, others, others, 0.0);
    const Eigen::VectorXd expected = DenseBasis(member->network, records[q]) * refit;
    ASSERT_EQ(member->held_out_drift[q].size(), expected.size());
    // The code solves the normal equations (LDLT), the reference the
    // stacked system (QR): the cumulated basis has a condition number of
    // about 1e5, so the two agree to about 1e-5 of the drift, not to 1e-15.
    const double scale = expected.lpNorm<Eigen::Infinity>();
    const double error = (member->held_out_drift[q] - expected).lpNorm<Eigen::Infinity>();
    EXPECT_LT(error, 1e-4 * scale) << "record " << q;
    // Not the in-sample fit: leaving the record out moved the solution by
    // much more than that agreement.
    const Eigen::VectorXd in_sample =
        DenseBasis(member->network, records[q]) * OutputLayer(member->network);
    EXPECT_GT((member->held_out_drift[q] - in_sample).lpNorm<Eigen::Infinity>(), 100.0 * error)
        << "record " << q;
  }
}

TEST(StartOutputErrorTest, HeldOutSolutionsAreTheOnesBehindTheHeldOutCurves) {
  const std::vector<DriftRecord> records = MakeRecords();
  auto member = StartOutputError(kShape, records, OutputErrorOptions{}, 5);
  ASSERT_TRUE(member.ok()) << member.status();
  ASSERT_EQ(member->held_out_theta.size(), records.size());
  for (std::size_t q = 0; q < records.size(); ++q) {
    const Eigen::VectorXd& theta = member->held_out_theta[q];
    const Eigen::VectorXd curve = DenseBasis(member->network, records[q]) * theta;
    const double scale = curve.lpNorm<Eigen::Infinity>();
    EXPECT_LT((curve - member->held_out_drift[q]).lpNorm<Eigen::Infinity>(), 1e-9 * scale)
        << "record " << q;
    // SetOutputLayer makes the network the record is scored on.
    Network without = member->network;
    const Eigen::VectorXd modes = SetOutputLayer(theta, false, without);
    EXPECT_EQ(OutputLayer(without), theta.head(kHidden + 1)) << "record " << q;
    EXPECT_EQ(modes.size(), 0);
    EXPECT_EQ(without.params().head(without.num_params() - kHidden - 1),
              member->network.params().head(member->network.num_params() - kHidden - 1));
  }
}

// With the ridge on, the held-out solve keeps the full set's ridge level
// (header step 3: one K x K solve with the record's share removed).
TEST(StartOutputErrorTest, LeaveOneRecordOutKeepsTheFullSetsRidge) {
  const std::vector<DriftRecord> records = MakeRecords();
  OutputErrorOptions o;
  o.ridge = 1e-4;
  auto member = StartOutputError(kShape, records, o, 5);
  ASSERT_TRUE(member.ok()) << member.status();
  const Eigen::VectorXd refit =
      DenseSolve(member->network, records, {1, 2, 3}, {0, 1, 2, 3}, o.ridge);
  const Eigen::VectorXd expected = DenseBasis(member->network, records[0]) * refit;
  EXPECT_LT((member->held_out_drift[0] - expected).lpNorm<Eigen::Infinity>(),
            1e-6 * expected.lpNorm<Eigen::Infinity>());
  // The refit's own (three-record) ridge would be another, measurably
  // different solution: the test can tell the two conventions apart.
  const Eigen::VectorXd own = DenseSolve(member->network, records, {1, 2, 3}, {1, 2, 3}, o.ridge);
  EXPECT_GT((DenseBasis(member->network, records[0]) * own - expected).lpNorm<Eigen::Infinity>(),
            1e-5 * expected.lpNorm<Eigen::Infinity>());
}

// Two neighbour modes beside the start mode; the bias is exactly
// offset_m + slope_m u while in mode m and nothing the network explains.
TEST(StartOutputErrorTest, RecoversConstructedModeCoefficients) {
  const double offset[2] = {0.08, -0.05};
  const double slope[2] = {1.5, -2.0};
  std::vector<DriftRecord> records = MakeRecords();
  for (std::size_t q = 0; q < records.size(); ++q) {
    DriftRecord& r = records[q];
    const Eigen::Index n = r.bias.size();
    r.mode_basis = Eigen::MatrixXd::Zero(n, 4);
    for (Eigen::Index t = 0; t < n; ++t) {
      // Mode sequence: start mode, then 1, then start, then 2 (by quarters,
      // shifted per record).
      const Eigen::Index quarter = ((t + 17 * static_cast<Eigen::Index>(q)) * 4 / n) % 4;
      const int mode = quarter == 1 ? 0 : (quarter == 3 ? 1 : -1);
      const double u = t >= kFirstFeatureSample ? r.x(0, t - kFirstFeatureSample) : r.x(0, 0);
      r.bias[t] = 0.0;
      if (mode >= 0) {
        r.mode_basis(t, 2 * mode) = 1.0;
        r.mode_basis(t, 2 * mode + 1) = u;
        r.bias[t] = offset[mode] + slope[mode] * u;
      }
    }
  }
  OutputErrorOptions o;
  o.ridge = 1e-12;
  auto member = StartOutputError(kShape, records, o, 3);
  ASSERT_TRUE(member.ok()) << member.status();
  ASSERT_EQ(member->mode_coefficients.size(), 4);
  for (int m = 0; m < 2; ++m) {
    EXPECT_NEAR(member->mode_coefficients[2 * m], offset[m], 1e-5) << "mode " << m;
    EXPECT_NEAR(member->mode_coefficients[2 * m + 1], slope[m], 1e-5) << "mode " << m;
  }
  // Nothing left for the network to do.
  EXPECT_LT(OutputLayer(member->network).lpNorm<Eigen::Infinity>(), 1e-4);
}

TEST(StartOutputErrorTest, RejectsNoRecordsAndBadShapes) {
  EXPECT_THAT(StartOutputError(kShape, {}, {}, 1), StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(StartOutputError({3, 1}, MakeRecords(), {}, 1),
              StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(StartOutputError({2, 4, 1}, MakeRecords(), {}, 1),
              StatusIs(absl::StatusCode::kInvalidArgument));
  std::vector<DriftRecord> mixed = MakeRecords();
  mixed[1].mode_basis = Eigen::MatrixXd::Zero(mixed[1].bias.size(), 2);
  EXPECT_THAT(StartOutputError(kShape, mixed, {}, 1), StatusIs(absl::StatusCode::kInvalidArgument));
}

}  // namespace
}  // namespace gyrocomp
