#ifndef GYROCOMP_TESTS_TESTUTIL_NOISE_SYNTH_H_
#define GYROCOMP_TESTS_TESTUTIL_NOISE_SYNTH_H_

// Seeded synthetic gyro noise of known IEEE Std 952 coefficients, for
// known-answer tests of core/metrics/noise_coefficients.h. One value per
// sample period tau0_s, in the unit of the level parameters (Hz).

#include <cmath>
#include <complex>
#include <cstddef>
#include <numbers>
#include <random>
#include <vector>

namespace gyrocomp::testing {

// White rate noise of standard deviation sigma per sample:
//   σ²(τ) = σ² τ0 / τ, so N = σ √τ0.
inline void AddWhite(double sigma, std::mt19937_64& rng, std::vector<double>* y) {
  std::normal_distribution<double> g(0.0, sigma);
  for (double& v : *y) v += g(rng);
}

// Random walk of rate with step standard deviation `step`: the discrete walk
// has σ²(m) = step² (m/3 + 1/(6m)) exactly, i.e. K = step / √τ0 plus a
// white part N² = step² τ0 / 6.
inline void AddRandomWalk(double step, std::mt19937_64& rng, std::vector<double>* y) {
  std::normal_distribution<double> g(0.0, step);
  double walk = 0.0;
  for (double& v : *y) {
    walk += g(rng);
    v += walk;
  }
}

// In-place radix-2 FFT with sign +1 (inverse without the 1/n).
// REQUIRES: a->size() is a power of two.
inline void InverseFftUnscaled(std::vector<std::complex<double>>* a) {
  const std::size_t n = a->size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap((*a)[i], (*a)[j]);
  }
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const double angle = 2.0 * std::numbers::pi / static_cast<double>(len);
    const std::complex<double> w_len(std::cos(angle), std::sin(angle));
    for (std::size_t i = 0; i < n; i += len) {
      std::complex<double> w(1.0, 0.0);
      for (std::size_t k = 0; k < len / 2; ++k) {
        const std::complex<double> u = (*a)[i + k];
        const std::complex<double> v = (*a)[i + k + len / 2] * w;
        (*a)[i + k] = u + v;
        (*a)[i + k + len / 2] = u - v;
        w *= w_len;
      }
    }
  }
}

// Gaussian noise by spectral synthesis: a sum of the n/2 - 1 Fourier
// sinusoids of the record, bin k with Gaussian quadratures of variance
// bin_variance(k) each. REQUIRES: y->size() is a power of two.
template <typename BinVariance>
void AddSpectralSynthesis(BinVariance bin_variance, std::mt19937_64& rng, std::vector<double>* y) {
  const std::size_t n = y->size();
  std::vector<std::complex<double>> z(n);
  std::normal_distribution<double> g(0.0, 1.0);
  for (std::size_t k = 1; k < n / 2; ++k) {
    const double sd = std::sqrt(bin_variance(k));
    const double a = sd * g(rng);
    const double b = sd * g(rng);
    // (1/n)(Z_k e^{iθ} + conj(Z_k) e^{-iθ}) = a cos θ + b sin θ.
    z[k] = std::complex<double>(a, -b) * (static_cast<double>(n) / 2.0);
    z[n - k] = std::conj(z[k]);
  }
  InverseFftUnscaled(&z);
  for (std::size_t i = 0; i < n; ++i) {
    (*y)[i] += z[i].real() / static_cast<double>(n);
  }
}

// Expected Allan variance at averaging factor m of AddSpectralSynthesis's
// process on n samples: each sinusoid of angular frequency ω = 2πk/n (per
// sample) and variance v passes the m-average difference with
//   |H|² = 4 sin⁴(mω/2) / (m² sin²(ω/2)),
// so AVAR(m) = Σ_k v_k · 2 sin⁴(π k m/n) / (m² sin²(π k/n)).
template <typename BinVariance>
double SpectralSynthesisExpectedAvar(BinVariance bin_variance, std::size_t n, int m) {
  double total = 0.0;
  for (std::size_t k = 1; k < n / 2; ++k) {
    const double x = std::numbers::pi * static_cast<double>(k) / static_cast<double>(n);
    const double s_m = std::sin(m * x);
    const double s_1 = std::sin(x);
    total +=
        bin_variance(k) * 2.0 * s_m * s_m * s_m * s_m / (static_cast<double>(m) * m * s_1 * s_1);
  }
  return total;
}

// Flicker (1/f) rate noise, point-sampled: bin k gets variance h / k, a
// one-sided PSD h_-1 / f with h_-1 = h, for every sample period. For B of
// IEEE 952 (two-sided PSD B² / (2π f)), h = B² / π. REQUIRES: y->size() is
// a power of two.
inline void AddFlicker(double h, std::mt19937_64& rng, std::vector<double>* y) {
  AddSpectralSynthesis([h](std::size_t k) { return h / static_cast<double>(k); }, rng, y);
}

// Expected Allan variance of AddFlicker's process on n samples.
inline double FlickerExpectedAvar(double h, std::size_t n, int m) {
  return SpectralSynthesisExpectedAvar([h](std::size_t k) { return h / static_cast<double>(k); }, n,
                                       m);
}

// Flicker as an integrating sensor (a ring laser gyro's fringe counter)
// sees it: each sample the average over its period of a continuous rate
// of one-sided PSD h / f. Sampling the averages folds every image of the
// spectrum onto the record's bins, so bin k (f = k/n per sample) gets
//   S(f) = h sin²(πf)/π² Σ_{j ∈ Z} 1/|f + j|³,
// and its Allan variance is the flat floor 2 ln 2 · h from m = 1 on (the
// point samples of AddFlicker lie above it at m < 16), down to the
// missing frequencies below 1/n at the last octaves.
inline double IntegratedFlickerBinVariance(double h, std::size_t n, std::size_t k) {
  const double f = static_cast<double>(k) / static_cast<double>(n);
  constexpr int kImages = 64;
  double images = 1.0 / (f * f * f);
  for (int j = 1; j <= kImages; ++j) {
    const double below = j - f, above = j + f;
    images += 1.0 / (below * below * below) + 1.0 / (above * above * above);
  }
  // Σ_{j > J} 1/(j ± f)³ ≈ 1 / (2 (J + 1/2 ± f)²).
  const double lo = kImages + 0.5 - f, hi = kImages + 0.5 + f;
  images += 0.5 / (lo * lo) + 0.5 / (hi * hi);
  const double s = std::sin(std::numbers::pi * f);
  return h * s * s / (std::numbers::pi * std::numbers::pi) * images / static_cast<double>(n);
}

// REQUIRES: y->size() is a power of two.
inline void AddIntegratedFlicker(double h, std::mt19937_64& rng, std::vector<double>* y) {
  const std::size_t n = y->size();
  AddSpectralSynthesis([h, n](std::size_t k) { return IntegratedFlickerBinVariance(h, n, k); }, rng,
                       y);
}

inline double IntegratedFlickerExpectedAvar(double h, std::size_t n, int m) {
  return SpectralSynthesisExpectedAvar(
      [h, n](std::size_t k) { return IntegratedFlickerBinVariance(h, n, k); }, n, m);
}

// A linear rate ramp r per second: σ(τ) = r τ / √2 exactly.
inline void AddRamp(double r_per_s, double tau0_s, std::vector<double>* y) {
  for (std::size_t i = 0; i < y->size(); ++i) {
    (*y)[i] += r_per_s * tau0_s * static_cast<double>(i);
  }
}

}  // namespace gyrocomp::testing

#endif  // GYROCOMP_TESTS_TESTUTIL_NOISE_SYNTH_H_
