#include "core/train/output_error_start.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "Eigen/Cholesky"
#include "core/base/status_macros.h"
#include "core/data/features.h"
#include "core/metrics/statistics.h"
#include "core/nn/activation.h"
#include "core/nn/uniform_random.h"

namespace gyrocomp {
namespace {

// Noise level of feature row `row` over the records. Noise-free data has a
// MAD of 0; then a thousandth of the largest magnitude sets the scale.
double FeatureNoise(const std::vector<DriftRecord>& records, int row) {
  std::vector<double> v;
  double largest = 0.0;
  for (const DriftRecord& r : records) {
    for (Eigen::Index t = 0; t < r.x.cols(); ++t) {
      v.push_back(r.x(row, t));
      largest = std::max(largest, std::fabs(r.x(row, t)));
    }
  }
  const double s = RobustStd(std::move(v));
  if (s > 0.0) return s;
  return largest > 0.0 ? largest * 1e-3 : 1.0;
}

// Activations of the last hidden layer for every column of x, computed as
// Network::Forward does (same Tanh), one row per unit.
Eigen::MatrixXd LastHidden(const std::vector<int>& sizes, const Eigen::VectorXd& p,
                           const Eigen::MatrixXd& x) {
  Eigen::MatrixXd a = x;
  Eigen::Index offset = 0;
  for (std::size_t l = 1; l + 1 < sizes.size(); ++l) {
    const int rows = sizes[l];
    const int cols = sizes[l - 1];
    const Eigen::Map<const Eigen::MatrixXd> w(p.data() + offset, rows, cols);
    offset += static_cast<Eigen::Index>(rows) * cols;
    const Eigen::Map<const Eigen::VectorXd> b(p.data() + offset, rows);
    offset += rows;
    Eigen::MatrixXd z = w * a;
    z.colwise() += b;
    a = z.unaryExpr([](double v) { return Tanh(v); });
  }
  return a;
}

// Draws hidden layer 1 as the header says, in place in the flat parameters
// (W1 is h1 x 3 column-major, then b1).
void DrawFirstLayer(const std::vector<DriftRecord>& train, const OutputErrorOptions& o, int h1,
                    std::uint64_t seed, Eigen::VectorXd& p) {
  const double noise1 = FeatureNoise(train, 1);
  const double noise2 = FeatureNoise(train, 2);
  SplitMix64 random(seed ^ 0x5DEECE66Dull);
  auto uniform01 = [&] { return 0.5 + 0.5 * random.NextSymmetricUnit(); };
  auto sign = [&] { return random.NextSymmetricUnit() < 0.0 ? -1.0 : 1.0; };
  const double log_lo = std::log(o.rate_min);
  const double log_span = std::log(o.rate_max) - log_lo;
  for (int h = 0; h < h1; ++h) {
    const double w0 = o.level_scale * random.NextSymmetricUnit();
    const double m1 = std::exp(log_lo + log_span * uniform01());
    const double m2 = std::exp(log_lo + log_span * uniform01());
    const double s1 = sign();
    const double s2 = sign();
    const double centre = uniform01();
    p[h] = w0;
    p[h1 + h] = s1 / (m1 * noise1);
    p[2 * h1 + h] = o.second_difference_gain * s2 / (m2 * noise2);
    p[3 * h1 + h] = -w0 * centre + 0.5 * random.NextSymmetricUnit();
  }
}

// The drift row at which column k of r.x is applied.
Eigen::Index AppliedRow(const DriftRecord& r, Eigen::Index k) {
  return r.applied_row.empty() ? k + kFirstFeatureSample
                               : r.applied_row[static_cast<std::size_t>(k)];
}

// S_r of the header, centred: row t is the cumulative sum of the basis of
// the samples applied by row t (rows 0 and 1 are zero before centring),
// then the record's mode basis (hop tracking) as it is.
Eigen::MatrixXd CumulativeBasis(const std::vector<int>& sizes, const Eigen::VectorXd& p,
                                const DriftRecord& r, bool anchored) {
  const int hidden = sizes[sizes.size() - 2];
  const int k = anchored ? hidden : hidden + 1;
  const Eigen::Index modes = r.mode_basis.cols();
  Eigen::MatrixXd phi = LastHidden(sizes, p, r.x);
  if (anchored) phi -= LastHidden(sizes, p, r.still);
  const Eigen::Index n = r.bias.size();
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(n, k + modes);
  Eigen::RowVectorXd acc = Eigen::RowVectorXd::Zero(k);
  Eigen::Index column = 0;
  for (Eigen::Index t = 0; t < n; ++t) {
    for (; column < phi.cols() && AppliedRow(r, column) == t; ++column) {
      acc.head(hidden) += phi.col(column).transpose();
      if (!anchored) acc[hidden] += 1.0;
    }
    s.row(t).head(k) = acc;
  }
  if (modes > 0) s.rightCols(modes) = r.mode_basis;
  s.rowwise() -= s.colwise().mean();
  return s;
}

}  // namespace

Eigen::VectorXd SetOutputLayer(const Eigen::VectorXd& theta, bool anchored, Network& network) {
  const std::vector<int> sizes = network.layer_sizes();
  const int hidden = sizes[sizes.size() - 2];
  const Eigen::Index network_columns = anchored ? hidden : hidden + 1;
  Eigen::VectorXd p = network.params();
  const Eigen::Index out = p.size() - (hidden + 1);  // W_L (1 x hidden), then b_L
  p.segment(out, hidden) = theta.head(hidden);
  p[p.size() - 1] = anchored ? 0.0 : theta[hidden];
  network.set_params(p);
  return theta.tail(theta.size() - network_columns);
}

absl::StatusOr<OutputErrorMember> StartOutputError(const std::vector<int>& sizes,
                                                   const std::vector<DriftRecord>& train,
                                                   const OutputErrorOptions& o,
                                                   std::uint64_t seed) {
  if (train.empty()) return absl::InvalidArgumentError("output-error start needs records");
  if (sizes.size() < 3 || sizes.front() != kNumFeatures || sizes.back() != 1) {
    return absl::InvalidArgumentError(
        "output-error start needs {3, hidden..., 1} with at least one hidden layer");
  }
  GYRO_ASSIGN_OR_RETURN(Network net, Network::CreateRandom(sizes, seed));
  Eigen::VectorXd p = net.params();
  DrawFirstLayer(train, o, sizes[1], seed, p);

  const int hidden = sizes[sizes.size() - 2];
  const Eigen::Index modes = train.front().mode_basis.cols();
  for (const DriftRecord& r : train) {
    if (r.mode_basis.cols() != modes) {
      return absl::InvalidArgumentError("output-error start: records disagree on the modes");
    }
  }
  const int network_columns = o.anchored ? hidden : hidden + 1;
  const Eigen::Index k = network_columns + modes;
  std::vector<Eigen::MatrixXd> basis;
  std::vector<Eigen::MatrixXd> share_n;  // w_r S_r' S_r
  std::vector<Eigen::VectorXd> share_v;  // w_r S_r' C b̄_r
  Eigen::MatrixXd n_all = Eigen::MatrixXd::Zero(k, k);
  Eigen::VectorXd v_all = Eigen::VectorXd::Zero(k);
  for (const DriftRecord& r : train) {
    basis.push_back(CumulativeBasis(sizes, p, r, o.anchored));
    const Eigen::MatrixXd& s = basis.back();
    const Eigen::VectorXd y = r.bias.array() - r.bias.mean();
    Eigen::MatrixXd nr = Eigen::MatrixXd::Zero(k, k);
    nr.selfadjointView<Eigen::Lower>().rankUpdate(s.transpose(), r.weight);
    nr = nr.selfadjointView<Eigen::Lower>();
    share_v.push_back(r.weight * (s.transpose() * y));
    n_all += nr;
    v_all += share_v.back();
    share_n.push_back(std::move(nr));
  }
  // The ridge is relative to each block's mean diagonal: the network's
  // cumulated columns and the mode levels differ in scale by orders.
  Eigen::VectorXd ridge(k);
  const auto block_ridge = [&](Eigen::Index first, Eigen::Index size) {
    if (size == 0) return;
    const double mean_diag = n_all.diagonal().segment(first, size).mean();
    ridge.segment(first, size).setConstant(o.ridge * (mean_diag > 0.0 ? mean_diag : 1.0));
  };
  block_ridge(0, network_columns);
  block_ridge(network_columns, modes);
  auto solve = [&](Eigen::MatrixXd a, const Eigen::VectorXd& b) {
    a.diagonal() += ridge;
    return Eigen::VectorXd(a.ldlt().solve(b));
  };
  const Eigen::VectorXd theta = solve(n_all, v_all);
  if (!theta.allFinite()) {
    return absl::InternalError("output-error start: least-squares solve was not finite");
  }
  net.set_params(p);
  Eigen::VectorXd mode_coefficients = SetOutputLayer(theta, o.anchored, net);

  OutputErrorMember member{std::move(net), {}, {}, std::move(mode_coefficients)};
  if (train.size() > 1) {
    for (std::size_t q = 0; q < train.size(); ++q) {
      Eigen::VectorXd theta_q = solve(n_all - share_n[q], v_all - share_v[q]);
      member.held_out_drift.push_back(basis[q] * theta_q);
      member.held_out_theta.push_back(std::move(theta_q));
    }
  }
  return member;
}

}  // namespace gyrocomp
