#ifndef GYROCOMP_CORE_METRICS_ALLAN_H_
#define GYROCOMP_CORE_METRICS_ALLAN_H_

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "absl/status/statusor.h"

namespace gyrocomp {

// Allan deviation of evenly sampled frequency data y_0 .. y_{n-1} (for a
// gyro: bias in Hz, one value per sample period tau0), following NIST SP
// 1065 (Riley, "Handbook of Frequency Stability Analysis"). The result is in
// the unit of the values. m is the averaging factor, tau = m * tau0.
// Pure functions, thread-safe. The non-overlapping estimator as additive
// sums over a stream (octave m only) is AllanAccumulator
// (core/metrics/allan_accumulator.h).

// Non-overlapping: with M = floor(n / m) block means ȳ_k of m samples each
// (a partial trailing block is dropped),
//   AVAR(m) = 1 / (2 (M - 1)) Σ_{k=0}^{M-2} (ȳ_{k+1} - ȳ_k)^2.
// Returns sqrt(AVAR). INVALID_ARGUMENT when m < 1; OUT_OF_RANGE when
// n < 2m (fewer than two blocks).
absl::StatusOr<double> AllanDeviation(std::span<const double> values, int m);

// Overlapping:
//   AVAR(m) = 1 / (2 m^2 (n - 2m + 1))
//             Σ_{j=0}^{n-2m} ( Σ_{i=j}^{j+m-1} (y_{i+m} - y_i) )^2.
// Equal to AllanDeviation at m = 1. Computed from long-double prefix sums of
// the mean-removed data, O(n) per m. Returns sqrt(AVAR). INVALID_ARGUMENT
// when m < 1; OUT_OF_RANGE when n < 2m + 1.
absl::StatusOr<double> OverlappingAllanDeviation(std::span<const double> values, int m);

// Octave grid of averaging factors m = 1, 2, 4, 8, ... kept while
// n >= 2m + 1, i.e. while the overlapping estimator has at least one term.
// The last points rest on few terms (wide confidence intervals); see
// AllanPoint::num_terms. Empty for n < 3.
std::vector<int> OctaveTauGrid(std::size_t num_values);

struct AllanPoint {
  int averaging_factor = 0;    // m
  double tau_s = 0.0;          // m * sample_period_s
  double adev_hz = 0.0;        // Allan deviation, unit of the values (Hz)
  std::int64_t num_terms = 0;  // squared differences averaged: n - 2m + 1
};

// Overlapping Allan deviation at every m of OctaveTauGrid(values.size()),
// in increasing tau. Empty for fewer than 3 values.
// REQUIRES: sample_period_s > 0.
std::vector<AllanPoint> OverlappingAllanCurve(std::span<const double> values,
                                              double sample_period_s);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_METRICS_ALLAN_H_
