#ifndef GYROCOMP_CORE_METRICS_NOISE_COEFFICIENTS_H_
#define GYROCOMP_CORE_METRICS_NOISE_COEFFICIENTS_H_

#include <cstdint>
#include <vector>

#include "core/metrics/allan.h"

namespace gyrocomp {

// IEEE Std 952-1997 Annex C (and IEEE Std 647 for ring laser gyros) noise
// coefficients read off an overlapping Allan deviation curve. In native
// units (the curve's unit, Hz of beat frequency, and seconds):
//   angle random walk  N  σ(τ) = N / √τ        N in Hz·√s   (σ at τ = 1 s)
//   bias instability   B  σ(τ) = 0.664 B       B in Hz      (flat floor)
//   rate random walk   K  σ(τ) = K √(τ / 3)    K in Hz/√s   (σ at τ = 3 s)
//   rate ramp          R  σ(τ) = R τ / √2      R in Hz/s
// (0.664 = √(2 ln 2 / π), the flicker floor for a rate PSD B² / (2π f)).
// core/metrics/units.h converts them to °/√h, °/h, °/h/√h and °/h/h.
//
// The fit. The terms are independent, so their Allan variances add:
//   σ²(τ) = N²/τ + (2 ln 2/π) B² + K² τ/3 + R² τ²/2.
// The four coefficients (N², B², K², R²) >= 0 are fitted by non-negative
// weighted least squares on the AVAR of every point of the curve. A point at
// averaging factor m has K_c = (num_terms + 2m - 1) / m independent clusters
// (n / m for one record of n samples; slightly fewer than the sum for pooled
// records) and the IEEE 952 / Lesage-Audoin percentage error of its Allan
// deviation
//   ε = 1 / √(2 (K_c - 1)),
// so its AVAR has relative standard error 2ε; the weights are
// 1 / (2 ε σ²_model)², iterated three times from σ²_data (points with
// K_c < 2 are left out). The exact NNLS optimum is found by solving every
// subset of active terms and keeping the best non-negative one.
//
// Identifiability and range. At each point, a term's share is its part of
// the fitted AVAR. A term is identified when it has a share >= kDominantShare
// at >= kMinDominantPoints points with K_c >= kMinRangeClusters; its fit
// range is the τ span of those points. Otherwise it is "not identifiable"
// from this record (value still reported as fitted, usually 0).
//
// Uncertainty. The fit is linear in the points' AVAR estimates at its
// final weights and active set: x = A σ̂², A = (GᵀWG)⁻¹GᵀW. So
// Var(x_j) = A_j Σ A_jᵀ, with Σ the covariance of the estimates under the
// fitted model (core/metrics/allan_covariance.h: per point the variance
// behind NIST SP 1065's equivalent degrees of freedom for each noise type,
// between points the correlation of the overlapping clusters). The
// reported 1σ relative uncertainty of √x_j is ½ sd(x_j) / x_j. It is the
// statistical error only: a record whose noise departs from the four-term
// model (e.g. point-sampled rather than integrated flicker, which lies
// above the floor at τ < 16 τ0) can bias a term by more; docs/METRICS.md
// "Uncertainty" gives the measured coverage.
// Pure functions, thread-safe.

inline constexpr double kDominantShare = 0.5;
inline constexpr int kMinDominantPoints = 2;
inline constexpr double kMinRangeClusters = 8.0;
// √(2 ln 2 / π): σ of the flicker floor in units of B.
inline constexpr double kFlickerFloorFactor = 0.6642824702679523;

struct NoiseTerm {
  bool identified = false;
  // Native unit, see above; the fitted value even when not identified.
  double value = 0.0;
  // 1σ relative (statistical) uncertainty of value (0 when not
  // identified).
  double relative_uncertainty = 0.0;
  // Averaging times the term was read on, seconds (0 when not identified).
  double tau_min_s = 0.0;
  double tau_max_s = 0.0;
  int num_points = 0;  // points in that range
};

struct NoiseCoefficients {
  NoiseTerm angle_random_walk;  // N, Hz·√s
  NoiseTerm bias_instability;   // B, Hz
  NoiseTerm rate_random_walk;   // K, Hz/√s
  NoiseTerm rate_ramp;          // R, Hz/s
};

// Independent clusters of a curve point: (num_terms + 2m - 1) / m.
double IndependentClusters(const AllanPoint& point);

// Fits the curve (any order; points with no independent pair of clusters or
// a non-finite deviation are skipped). A curve with nothing to fit gives
// four unidentified zero terms.
NoiseCoefficients FitNoiseCoefficients(const std::vector<AllanPoint>& curve);

// The fitted model's Allan deviation at tau_s (all four terms, identified or
// not), for drawing the fit over the measured curve. REQUIRES: tau_s > 0.
double ModelAllanDeviation(const NoiseCoefficients& c, double tau_s);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_METRICS_NOISE_COEFFICIENTS_H_
