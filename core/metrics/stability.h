#ifndef GYROCOMP_CORE_METRICS_STABILITY_H_
#define GYROCOMP_CORE_METRICS_STABILITY_H_

#include <cstdint>
#include <span>

#include "absl/status/statusor.h"

namespace gyrocomp {

// Conventional averaging times for quoting gyro bias stability.
inline constexpr double kShortStabilityAveragingS = 10.0;
inline constexpr double kLongStabilityAveragingS = 100.0;

struct BiasStabilityResult {
  double stability_hz = 0.0;    // sample std (n-1) of the block means
  int samples_per_block = 0;    // round(averaging_s / sample_period_s)
  double averaging_s = 0.0;     // samples_per_block * sample_period_s
  std::int64_t num_blocks = 0;  // complete blocks used, >= 2
};

// Bias stability: the 1-sigma spread of the bias averaged over
// `averaging_s`. The values (one per sample_period_s) are cut into
// consecutive non-overlapping blocks of samples_per_block samples, a partial
// trailing block is dropped, and the result is the sample standard deviation
// (n-1 denominator) of the block means. Block length is rounded to whole
// samples; the averaging actually used is reported.
// INVALID_ARGUMENT when sample_period_s or averaging_s is not finite and
// positive, or averaging_s rounds to zero samples; OUT_OF_RANGE when fewer
// than two complete blocks fit (the record is too short for that averaging).
// The result is never NaN for finite input. Thread-safe.
absl::StatusOr<BiasStabilityResult> BiasStability(std::span<const double> values,
                                                  double sample_period_s, double averaging_s);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_METRICS_STABILITY_H_
