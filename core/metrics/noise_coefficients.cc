#include "core/metrics/noise_coefficients.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/metrics/allan.h"
#include "core/metrics/allan_covariance.h"

namespace gyrocomp {
namespace {

constexpr int kTerms = 4;  // N², B², K², R² in this order
constexpr int kReweightIterations = 3;

// The AVAR of each term per unit coefficient at tau:
//   N²/τ, (2 ln 2/π) B², K² τ/3, R² τ²/2.
std::array<double, kTerms> Basis(double tau_s) {
  return {1.0 / tau_s, kFlickerFloorFactor * kFlickerFloorFactor, tau_s / 3.0, tau_s * tau_s / 2.0};
}

struct FitPoint {
  AllanPoint point;
  double tau_s;
  double avar;
  double clusters;
  double epsilon;  // percentage error of the Allan deviation
};

using Coefficients = std::array<double, kTerms>;
using Matrix = std::array<Coefficients, kTerms>;

double ModelAvar(const Coefficients& x, double tau_s) {
  const std::array<double, kTerms> g = Basis(tau_s);
  double total = 0.0;
  for (int j = 0; j < kTerms; ++j) total += x[j] * g[j];
  return total;
}

// Weighted least squares restricted to the terms in `mask`, by Gaussian
// elimination with partial pivoting on the normal equations of the
// column-scaled design (the columns span ~10 decades). `inverse`, when
// given, receives (GᵀWG)⁻¹ of the terms in `mask` (zero elsewhere). Returns
// false when the system is singular.
bool SolveSubset(const std::vector<FitPoint>& points, const std::vector<double>& weights,
                 unsigned mask, Coefficients* x, Matrix* inverse = nullptr) {
  std::array<int, kTerms> cols{};
  int k = 0;
  for (int j = 0; j < kTerms; ++j) {
    if (mask & (1u << j)) cols[k++] = j;
  }
  if (static_cast<std::size_t>(k) > points.size()) return false;
  // Column norms for scaling.
  std::array<long double, kTerms> scale{};
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::array<double, kTerms> g = Basis(points[i].tau_s);
    for (int c = 0; c < k; ++c) {
      const long double v = std::sqrt(weights[i]) * g[cols[c]];
      scale[c] += v * v;
    }
  }
  for (int c = 0; c < k; ++c) {
    if (!(scale[c] > 0.0L)) return false;
    scale[c] = std::sqrt(scale[c]);
  }
  long double a[kTerms][2 * kTerms + 1] = {};
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::array<double, kTerms> g = Basis(points[i].tau_s);
    const long double sw = std::sqrt(static_cast<long double>(weights[i]));
    std::array<long double, kTerms> row{};
    for (int c = 0; c < k; ++c) row[c] = sw * g[cols[c]] / scale[c];
    const long double rhs = sw * points[i].avar;
    for (int r = 0; r < k; ++r) {
      for (int c = 0; c < k; ++c) a[r][c] += row[r] * row[c];
      a[r][k] += row[r] * rhs;
    }
  }
  // Augment with the identity to get the inverse (the covariance of the
  // scaled coefficients) alongside the solution.
  for (int r = 0; r < k; ++r) a[r][k + 1 + r] = 1.0L;
  const int width = 2 * k + 1;
  for (int p = 0; p < k; ++p) {
    int best = p;
    for (int r = p + 1; r < k; ++r) {
      if (std::fabs(a[r][p]) > std::fabs(a[best][p])) best = r;
    }
    if (!(std::fabs(a[best][p]) > 1e-14L)) return false;
    if (best != p) {
      for (int c = 0; c < width; ++c) std::swap(a[p][c], a[best][c]);
    }
    for (int r = 0; r < k; ++r) {
      if (r == p) continue;
      const long double f = a[r][p] / a[p][p];
      for (int c = p; c < width; ++c) a[r][c] -= f * a[p][c];
    }
  }
  *x = Coefficients{};
  if (inverse) *inverse = Matrix{};
  for (int c = 0; c < k; ++c) {
    (*x)[cols[c]] = static_cast<double>(a[c][k] / a[c][c] / scale[c]);
    if (!inverse) continue;
    for (int d = 0; d < k; ++d) {
      (*inverse)[cols[c]][cols[d]] =
          static_cast<double>(a[c][k + 1 + d] / a[c][c] / (scale[c] * scale[d]));
    }
  }
  return true;
}

double WeightedResidual(const std::vector<FitPoint>& points, const std::vector<double>& weights,
                        const Coefficients& x) {
  double total = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double r = ModelAvar(x, points[i].tau_s) - points[i].avar;
    total += weights[i] * r * r;
  }
  return total;
}

// Exact non-negative least squares for four unknowns: the NNLS optimum is
// the unconstrained optimum on its own active set, so the best feasible
// subset solution is it. `inverse` as in SolveSubset, for the optimum's
// active set.
Coefficients Nnls(const std::vector<FitPoint>& points, const std::vector<double>& weights,
                  Matrix* inverse = nullptr) {
  Coefficients best{};
  unsigned best_mask = 0;
  double best_residual = WeightedResidual(points, weights, best);
  for (unsigned mask = 1; mask < (1u << kTerms); ++mask) {
    Coefficients x;
    if (!SolveSubset(points, weights, mask, &x)) continue;
    bool feasible = true;
    for (double v : x) feasible = feasible && v >= 0.0 && std::isfinite(v);
    if (!feasible) continue;
    const double residual = WeightedResidual(points, weights, x);
    if (residual < best_residual) {
      best_residual = residual;
      best = x;
      best_mask = mask;
    }
  }
  if (inverse) {
    Coefficients unused;
    *inverse = Matrix{};
    if (best_mask != 0) {
      SolveSubset(points, weights, best_mask, &unused, inverse);
    }
  }
  return best;
}

// 1 / (2 ε v)²: the inverse variance of an AVAR estimate of expected value v.
std::vector<double> Weights(const std::vector<FitPoint>& points, const Coefficients* model) {
  std::vector<double> w(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    double v = model ? ModelAvar(*model, points[i].tau_s) : points[i].avar;
    if (!(v > 0.0)) v = points[i].avar;
    const double sd = 2.0 * points[i].epsilon * v;
    w[i] = 1.0 / (sd * sd);
  }
  return w;
}

// The identification and range of term j (uncertainty left 0).
NoiseTerm ReadTerm(const std::vector<FitPoint>& points, const Coefficients& x, int j) {
  NoiseTerm term;
  term.value = std::sqrt(x[j]);
  for (const FitPoint& p : points) {
    if (p.clusters < kMinRangeClusters) continue;
    const double total = ModelAvar(x, p.tau_s);
    if (!(total > 0.0)) continue;
    const double share = x[j] * Basis(p.tau_s)[j] / total;
    if (share < kDominantShare) continue;
    if (term.num_points == 0 || p.tau_s < term.tau_min_s) {
      term.tau_min_s = p.tau_s;
    }
    if (term.num_points == 0 || p.tau_s > term.tau_max_s) {
      term.tau_max_s = p.tau_s;
    }
    ++term.num_points;
  }
  if (term.num_points < kMinDominantPoints) {
    NoiseTerm unidentified;
    unidentified.value = term.value;
    return unidentified;
  }
  term.identified = true;
  return term;
}

// The 1σ relative uncertainty of √x_j: the fit is x = A σ̂² with
// A = (GᵀWG)⁻¹ GᵀW at its final weights and active set, so
// Var(x_j) = A_j Σ A_jᵀ with Σ the covariance of the points' AVAR
// estimates under the fitted model (allan_covariance.h), and
// d√x / √x = dx / (2x).
double RelativeUncertainty(const std::vector<FitPoint>& points, const std::vector<double>& weights,
                           const Matrix& inverse, const std::vector<double>& sigma,
                           const Coefficients& x, int j) {
  const std::size_t n = points.size();
  std::vector<double> row(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::array<double, kTerms> g = Basis(points[i].tau_s);
    for (int c = 0; c < kTerms; ++c) row[i] += inverse[j][c] * weights[i] * g[c];
  }
  double variance = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < n; ++k) variance += row[i] * sigma[i * n + k] * row[k];
  }
  return 0.5 * std::sqrt(std::fmax(variance, 0.0)) / x[j];
}

// Σ of the points' AVAR estimates under the model x, row-major.
std::vector<double> AvarCovariance(const std::vector<FitPoint>& points, const Coefficients& x) {
  const AllanNoiseModel model = {x[0], x[1], x[2], x[3]};
  const std::size_t n = points.size();
  std::vector<double> sigma(n * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = i; k < n; ++k) {
      sigma[i * n + k] = sigma[k * n + i] =
          AllanVarianceCovariance(model, points[i].point, points[k].point);
    }
  }
  return sigma;
}

}  // namespace

double IndependentClusters(const AllanPoint& point) {
  const double m = point.averaging_factor;
  if (!(m >= 1.0)) return 0.0;
  return (static_cast<double>(point.num_terms) + 2.0 * m - 1.0) / m;
}

NoiseCoefficients FitNoiseCoefficients(const std::vector<AllanPoint>& curve) {
  std::vector<FitPoint> points;
  for (const AllanPoint& p : curve) {
    const double clusters = IndependentClusters(p);
    const double avar = p.adev_hz * p.adev_hz;
    if (!(clusters >= 2.0) || !(p.tau_s > 0.0) || !std::isfinite(avar) || !(avar > 0.0)) {
      continue;
    }
    points.push_back({p, p.tau_s, avar, clusters, 1.0 / std::sqrt(2.0 * (clusters - 1.0))});
  }
  NoiseCoefficients out;
  if (points.empty()) return out;
  Matrix inverse{};
  std::vector<double> weights = Weights(points, nullptr);
  Coefficients x = Nnls(points, weights);
  for (int it = 1; it < kReweightIterations; ++it) {
    weights = Weights(points, &x);
    x = Nnls(points, weights, it + 1 == kReweightIterations ? &inverse : nullptr);
  }
  std::array<NoiseTerm*, kTerms> terms = {&out.angle_random_walk, &out.bias_instability,
                                          &out.rate_random_walk, &out.rate_ramp};
  std::vector<double> sigma;
  for (int j = 0; j < kTerms; ++j) {
    *terms[j] = ReadTerm(points, x, j);
    if (!terms[j]->identified) continue;
    if (sigma.empty()) sigma = AvarCovariance(points, x);
    terms[j]->relative_uncertainty = RelativeUncertainty(points, weights, inverse, sigma, x, j);
  }
  return out;
}

double ModelAllanDeviation(const NoiseCoefficients& c, double tau_s) {
  const Coefficients x = {c.angle_random_walk.value * c.angle_random_walk.value,
                          c.bias_instability.value * c.bias_instability.value,
                          c.rate_random_walk.value * c.rate_random_walk.value,
                          c.rate_ramp.value * c.rate_ramp.value};
  return std::sqrt(ModelAvar(x, tau_s));
}

}  // namespace gyrocomp
