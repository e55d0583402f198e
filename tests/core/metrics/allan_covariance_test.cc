#include "core/metrics/allan_covariance.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <vector>

#include "core/metrics/allan.h"
#include "gtest/gtest.h"

namespace gyrocomp {
namespace {

AllanPoint Point(std::int64_t n, int m, double tau0_s = 1.0) {
  return {m, m * tau0_s, 0.0, n - 2 * m + 1};
}

// NIST SP 1065 Table 5, overlapping Allan variance, N phase points.
double Table5Edf(int kind, double n, double m) {
  if (kind == 0) return (3 * (n - 1) / (2 * m) - 2 * (n - 2) / n) * 4 * m * m / (4 * m * m + 5);
  if (kind == 1) return 5 * n * n / (4 * m * (n + 3 * m));
  return (n - 2) / (m * (n - 3) * (n - 3)) * ((n - 1) * (n - 1) - 3 * m * (n - 1) + 4 * m * m);
}

// The diagonal is Var(σ̂²) = 2 σ⁴ / edf: the edf it implies agrees with
// Table 5's approximations (white FM to a few per mille, Howe, Allan &
// Barnes' flicker and random-walk FM fits to about 10 %).
TEST(AllanCovarianceTest, DiagonalGivesTheNistEquivalentDegreesOfFreedom) {
  const std::int64_t n = 4096;
  struct Kind {
    AllanNoiseModel model;
    int first_m;
    double tolerance;
  };
  const Kind kinds[] = {{{.white_fm = 2.0}, 1, 0.03},
                        {{.flicker_fm = 3.0}, 2, 0.10},
                        {{.random_walk_fm = 0.5}, 1, 0.12}};
  for (int kind = 0; kind < 3; ++kind) {
    for (int m = kinds[kind].first_m; 2 * m + 1 <= n; m *= 2) {
      const AllanPoint p = Point(n, m);
      const double avar = kind == 0   ? 2.0 / m
                          : kind == 1 ? 3.0 * 2.0 * std::log(2.0) / std::numbers::pi
                                      : 0.5 * m / 3.0;
      const double edf = 2.0 * avar * avar / AllanVarianceCovariance(kinds[kind].model, p, p);
      EXPECT_NEAR(edf / Table5Edf(kind, n + 1.0, m), 1.0, kinds[kind].tolerance)
          << "kind " << kind << " m " << m;
    }
  }
}

// An independent route for white and random-walk FM: each second
// difference d_j(m) as explicit weights on the underlying innovations
// (signed boxcars on white rate samples, tents on random-walk steps), and
// Cov(σ̂²(m), σ̂²(m')) = Σ_j Σ_k 2 (w_j · w'_k)² / (4 m² m'² M M').
double DirectCovariance(bool walk, std::int64_t n, int m1, int m2) {
  auto weights = [&](std::int64_t j, int m) {
    std::vector<double> w(static_cast<std::size_t>(n + 1), 0.0);
    for (std::int64_t i = 0; i < 2 * m; ++i) {
      const double box = i < m ? -1.0 : 1.0;  // y_{j+i}
      const double tent = i < m ? static_cast<double>(i + 1) : static_cast<double>(2 * m - i - 1);
      w[static_cast<std::size_t>(j + i + (walk ? 1 : 0))] = walk ? tent : box;
    }
    return w;
  };
  const std::int64_t n1 = n - 2 * m1 + 1, n2 = n - 2 * m2 + 1;
  std::vector<std::vector<double>> w2;
  for (std::int64_t k = 0; k < n2; ++k) w2.push_back(weights(k, m2));
  double total = 0.0;
  for (std::int64_t j = 0; j < n1; ++j) {
    const std::vector<double> w1 = weights(j, m1);
    for (std::int64_t k = 0; k < n2; ++k) {
      double c = 0.0;
      for (std::size_t i = 0; i < w1.size(); ++i) c += w1[i] * w2[k][i];
      total += 2.0 * c * c;
    }
  }
  return total / (4.0 * m1 * m1 * m2 * m2 * static_cast<double>(n1 * n2));
}

TEST(AllanCovarianceTest, MatchesTheDirectDoubleSum) {
  const std::int64_t n = 300;
  for (bool walk : {false, true}) {
    // The discrete walk is the continuous one plus white FM of a sixth of
    // its step variance: its phase has G(t) = (|t|³ - |t|) / 12.
    const AllanNoiseModel model =
        walk ? AllanNoiseModel{.white_fm = 1.0 / 6.0, .random_walk_fm = 1.0}
             : AllanNoiseModel{.white_fm = 1.0};
    for (int m1 : {1, 4, 32, 64}) {
      for (int m2 : {1, 8, 32, 64}) {
        const double direct = DirectCovariance(walk, n, m1, m2);
        const double got = AllanVarianceCovariance(model, Point(n, m1), Point(n, m2));
        // Exact where every lag with c != 0 is a node: white FM while
        // min(m1, m2) < 32 (c vanishes between its kinks), random-walk FM
        // for m1 = m2 < 32; within 1 % where the trapezoid rule steps in.
        const bool exact = std::min(m1, m2) < 32 && (!walk || m1 == m2);
        EXPECT_NEAR(got / direct, 1.0, exact ? 1e-9 : 0.01)
            << (walk ? "walk" : "white") << " m " << m1 << ", " << m2;
      }
    }
  }
}

TEST(AllanCovarianceTest, IsSymmetricAndScalesWithTheModel) {
  const std::int64_t n = 1 << 12;
  const AllanNoiseModel model = {.white_fm = 0.5, .flicker_fm = 0.2, .random_walk_fm = 1e-3};
  const AllanNoiseModel doubled = {.white_fm = 1.0, .flicker_fm = 0.4, .random_walk_fm = 2e-3};
  for (int m1 : {1, 16, 256}) {
    for (int m2 : {2, 64, 1024}) {
      const AllanPoint a = Point(n, m1, 0.01), b = Point(n, m2, 0.01);
      const double ab = AllanVarianceCovariance(model, a, b);
      EXPECT_GT(ab, 0.0);
      EXPECT_NEAR(AllanVarianceCovariance(model, b, a) / ab, 1.0, 1e-12);
      EXPECT_NEAR(AllanVarianceCovariance(doubled, a, b) / ab, 4.0, 1e-9);
    }
  }
}

// A ramp alone is deterministic: no spread. Beside noise it adds the cross
// term 4 r r' Σ n(L) c(L), r times the variance of Σ_j e_j, which
// telescopes to a few boundary terms: a small change only.
TEST(AllanCovarianceTest, RampAddsOnlyThroughTheNoise) {
  const std::int64_t n = 1 << 10;
  const AllanPoint p = Point(n, 8);
  EXPECT_EQ(AllanVarianceCovariance({.ramp = 1e-4}, p, p), 0.0);
  const double noise = AllanVarianceCovariance({.white_fm = 1.0}, p, p);
  const double both = AllanVarianceCovariance({.white_fm = 1.0, .ramp = 1e-4}, p, p);
  EXPECT_NE(both, noise);
  EXPECT_NEAR(both / noise, 1.0, 0.01);
}

}  // namespace
}  // namespace gyrocomp
