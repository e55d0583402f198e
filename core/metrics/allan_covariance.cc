#include "core/metrics/allan_covariance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <utility>
#include <vector>

#include "core/metrics/allan.h"

namespace gyrocomp {
namespace {

// The model in sample units (τ0 = 1; the τ0 powers cancel in the ratio):
// white FM variance per sample, flicker h = B²/π, random-walk step
// variance, ramp per sample.
struct SampleModel {
  double white;
  double flicker;
  double walk;
  double ramp;
};

// Generalized autocovariance of the phase at lag t samples. Double is
// enough: c below cancels at most ~1e10 of G's magnitude (|t|³ at a lag of
// 2^16 against c of a narrow and a wide point), leaving ~1e-6 relative.
double PhaseCovariance(const SampleModel& s, double t) {
  const double a = std::fabs(t);
  double g = -0.5 * s.white * a + s.walk * a * a * a / 12.0;
  if (s.flicker != 0.0 && a > 0.0) g += 0.5 * s.flicker * a * a * std::log(a);
  return g;
}

// c(L) = Cov(e_j(m1), e_{j+L}(m2)).
double DifferenceCovariance(const SampleModel& s, std::int64_t m1, std::int64_t m2,
                            std::int64_t lag) {
  constexpr std::array<double, 3> kTaps = {1.0, -2.0, 1.0};
  double c = 0.0;
  for (int p = 0; p < 3; ++p) {
    for (int q = 0; q < 3; ++q) {
      c += kTaps[p] * kTaps[q] * PhaseCovariance(s, static_cast<double>(lag + q * m2 - p * m1));
    }
  }
  return c;
}

// Nodes of the lag sum on [lo, hi]: every kink of c and of n(L), dense
// nodes (`dense` apart) within `reach` of c's kinks, geometric ones in
// between (each gap at most a quarter of its distance to the nearest dense
// region, and at least `dense`).
std::vector<std::int64_t> LagNodes(std::int64_t lo, std::int64_t hi,
                                   const std::vector<std::int64_t>& kinks,
                                   const std::vector<std::int64_t>& count_kinks, std::int64_t dense,
                                   std::int64_t reach) {
  std::vector<std::int64_t> nodes = {lo, hi};
  for (std::int64_t k : count_kinks) {
    if (k > lo && k < hi) nodes.push_back(k);
  }
  // Dense windows, merged.
  std::vector<std::pair<std::int64_t, std::int64_t>> windows;
  for (std::int64_t k : kinks) {
    const std::int64_t a = std::max(lo, k - reach), b = std::min(hi, k + reach);
    if (a <= b) windows.push_back({a, b});
  }
  std::sort(windows.begin(), windows.end());
  std::vector<std::pair<std::int64_t, std::int64_t>> merged;
  for (const auto& w : windows) {
    if (!merged.empty() && w.first <= merged.back().second) {
      merged.back().second = std::max(merged.back().second, w.second);
    } else {
      merged.push_back(w);
    }
  }
  for (const auto& [a, b] : merged) {
    for (std::int64_t v = a; v <= b; v += dense) nodes.push_back(v);
    nodes.push_back(b);
  }
  // Geometric fill of each gap between dense windows (and the ends).
  std::vector<std::int64_t> edges = {lo};
  for (const auto& [a, b] : merged) {
    edges.push_back(a);
    edges.push_back(b);
  }
  edges.push_back(hi);
  for (std::size_t i = 0; i + 1 < edges.size(); i += 2) {
    const std::int64_t a = edges[i], b = edges[i + 1];
    const bool left_dense = i > 0, right_dense = i + 2 < edges.size();
    for (std::int64_t v = a;;) {
      const std::int64_t from_left = left_dense ? v - a : b - a;
      const std::int64_t from_right = right_dense ? b - v : b - a;
      const std::int64_t step = std::max(dense, std::min(from_left, from_right) / 8);
      v += step;
      if (v >= b) break;
      nodes.push_back(v);
    }
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return nodes;
}

}  // namespace

double AllanVarianceCovariance(const AllanNoiseModel& model, const AllanPoint& a,
                               const AllanPoint& b) {
  const std::int64_t m1 = a.averaging_factor, m2 = b.averaging_factor;
  const std::int64_t n1 = a.num_terms, n2 = b.num_terms;
  const double tau0 = a.tau_s / static_cast<double>(m1);
  const SampleModel s = {model.white_fm / tau0, model.flicker_fm / std::numbers::pi,
                         model.random_walk_fm * tau0, std::sqrt(model.ramp) * tau0};
  // Lags with at least one pair: j < n1, j + L < n2.
  const std::int64_t lo = -(n1 - 1), hi = n2 - 1;
  // c's kinks at L = p m1 - q m2; n(L)'s at 0 and n2 - n1.
  std::vector<std::int64_t> kinks;
  for (int p = 0; p < 3; ++p) {
    for (int q = 0; q < 3; ++q) kinks.push_back(p * m1 - q * m2);
  }
  const std::int64_t m_min = std::min(m1, m2);
  const std::int64_t dense = std::max<std::int64_t>(1, m_min / 16);
  const std::vector<std::int64_t> nodes =
      LagNodes(lo, hi, kinks, {0, n2 - n1}, dense, 2 * m_min + dense);
  const double r1 = s.ramp * static_cast<double>(m1 * m1);
  const double r2 = s.ramp * static_cast<double>(m2 * m2);
  auto term = [&](std::int64_t lag) {
    const std::int64_t pairs = std::max<std::int64_t>(0, std::min({n1, n2, n1 + lag, n2 - lag}));
    const double c = DifferenceCovariance(s, m1, m2, lag);
    return static_cast<long double>(pairs) * (2.0 * c * c + 4.0 * r1 * r2 * c);
  };
  // Σ_{L=lo}^{hi} f(L) = trapezoid over the nodes + (f(lo) + f(hi)) / 2,
  // exact where the nodes are one apart.
  long double total = 0.0L;
  long double previous = term(nodes.front());
  total += 0.5L * previous;
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    const long double current = term(nodes[i]);
    total += 0.5L * static_cast<long double>(nodes[i] - nodes[i - 1]) * (previous + current);
    previous = current;
  }
  total += 0.5L * previous;
  const long double scale = 4.0L * static_cast<long double>(m1 * m1) *
                            static_cast<long double>(m2 * m2) * static_cast<long double>(n1) *
                            static_cast<long double>(n2);
  return static_cast<double>(total / scale);
}

}  // namespace gyrocomp
