#ifndef GYROCOMP_CORE_METRICS_ALLAN_COVARIANCE_H_
#define GYROCOMP_CORE_METRICS_ALLAN_COVARIANCE_H_

#include "core/metrics/allan.h"

namespace gyrocomp {

// The covariance of two overlapping Allan variance estimates of one record
// (core/metrics/allan.h), for Gaussian noise made of the IEEE Std 952 terms
// of core/metrics/noise_coefficients.h. Its diagonal is the variance whose
// equivalent degrees of freedom NIST SP 1065 tabulates (Table 5, from
// Howe, Allan & Barnes; Greenhall's edf algorithm computes it the same
// way); the off-diagonal terms are the correlation of neighbouring octave
// points, which is large for the red noises.
//
// Derivation. With phase x_t = τ0 Σ_{i<t} y_i in sample units, the
// estimate at averaging factor m over M second differences is
//   σ̂²(m) = Σ_{j<M} d_j² / (2 m² M τ0²),  d_j = x_{j+2m} - 2 x_{j+m} + x_j.
// Each d_j = r_m + e_j: a deterministic part r_m = R τ0² m² from the rate
// ramp and a zero-mean Gaussian part. For Gaussian e,
//   Cov(d_j², d'_k²) = 2 c² + 4 r_m r'_m c,   c = Cov(e_j, e'_k),
// and c depends only on the lag L = k - j:
//   c(L) = Σ_p Σ_q a_p b_q G(L + q - p),
// taps a = (1, -2, 1) at p = 0, m, 2m and b likewise at q = 0, m', 2m',
// G the generalized autocovariance of the phase (second differences remove
// any linear part, so G need only be defined up to one):
//   white FM (N²/τ):        G(t) = -(N² τ0 / 2) |t|
//   flicker FM (0.664² B²): G(t) = (B² τ0² / (2π)) t² ln|t|
//   random-walk FM (K²τ/3): G(t) = (K² τ0³ / 12) |t|³
// (t in samples; each gives exactly its σ²(τ) above at every m; the
// flicker G is the continuous-time 1/f process sampled, whose σ² is flat
// from m = 1 on). The double sum over j < M, k < M' is a sum over lags of
// n(L) = max(0, min(M, M', M + L, M' - L)) pairs:
//   Cov(σ̂²(m), σ̂²(m')) = Σ_L n(L) (2 c(L)² + 4 r_m r_m' c(L))
//                          / (4 m² m'² M M' τ0⁴).
// c has kinks only at the lags p - q; the sum takes every lag within
// 2 min(m, m') of them while min(m, m') < 32, else nodes min(m, m') / 16
// apart there, and geometrically spaced nodes (a gap of an eighth of the
// distance to the nearest kink window) in between, by the trapezoid rule:
// within 0.6 % of the every-lag sum in the checks, with O(log n) nodes per
// pair of points.
//
// Pooled curves (several records summed into one point) are treated as one
// record of num_terms differences: that counts pairs across record
// boundaries as correlated, a slight overestimate.
// Pure functions, thread-safe.

// The noise terms, as the squares the fit of noise_coefficients.h solves
// for, in their native units.
struct AllanNoiseModel {
  double white_fm = 0.0;        // N², Hz²·s
  double flicker_fm = 0.0;      // B², Hz²
  double random_walk_fm = 0.0;  // K², Hz²/s
  double ramp = 0.0;            // R², Hz²/s² (deterministic)
};

// Cov(σ̂²(a), σ̂²(b)) in Hz⁴ for two points of one curve (same τ0 =
// tau_s / averaging_factor). REQUIRES: both points have averaging_factor
// >= 1, num_terms >= 1 and tau_s > 0.
double AllanVarianceCovariance(const AllanNoiseModel& model, const AllanPoint& a,
                               const AllanPoint& b);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_METRICS_ALLAN_COVARIANCE_H_
