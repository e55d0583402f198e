#ifndef GYROCOMP_CORE_METRICS_SERIES_COMPARISON_H_
#define GYROCOMP_CORE_METRICS_SERIES_COMPARISON_H_

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/metrics/allan_accumulator.h"

namespace gyrocomp {

// Sufficient statistics of one compensated series, all additive: the sums
// of two streams (or two replicas' flushes) are the field-by-field sums.
//   std = sqrt(sum_sq / n - (sum / n)^2)   (population std over n samples,
//         records pooled; the values are compensated bias, near their mean,
//         so the difference loses few digits in double)
struct SeriesSums {
  double sum = 0.0;          // Σ y, Hz
  double sum_sq = 0.0;       // Σ y^2, Hz^2
  std::int64_t flagged = 0;  // samples whose flag word was not 0
  AllanSums allan;           // non-overlapping AVAR at the octave grid

  void Add(const SeriesSums& other);
  // nullopt for samples < 1.
  std::optional<double> Std(std::int64_t samples) const;
};

// Two series compared sample by sample on the same input (a primary model
// and a shadow model): the same samples and record boundaries, hence one
// sample count.
struct ComparisonSums {
  std::int64_t samples = 0;
  SeriesSums primary;
  SeriesSums shadow;

  void Add(const ComparisonSums& other);
};

// What ComparisonSums say, as CompareModels and `gyrocomp models compare`
// show it.
struct ComparisonPoint {
  std::int64_t averaging_factor = 0;  // m = 2^k
  double tau_s = 0.0;                 // m * sample_period_s
  double primary_adev_hz = 0.0;
  double shadow_adev_hz = 0.0;
  std::int64_t num_diffs = 0;
};
struct ComparisonSummary {
  std::int64_t samples = 0;
  double primary_std_hz = 0.0;  // 0 without samples
  double shadow_std_hz = 0.0;
  double std_ratio = 0.0;  // shadow / primary; 0 when primary_std_hz is 0
  std::int64_t primary_flagged = 0;
  std::int64_t shadow_flagged = 0;
  std::vector<ComparisonPoint> allan;  // the octaves with a difference
};
ComparisonSummary Summarize(const ComparisonSums& sums, double sample_period_s);

// Streams the two compensated series of one stream into ComparisonSums.
// Add() neither allocates nor locks: O(1) amortised per sample and
// series. Not thread-safe: one per stream.
class ComparisonAccumulator {
 public:
  // Differences (Allan) never cross a record boundary.
  void StartRecord();
  // The next samples of the current record: both series' values and flag
  // words (core/live/sample_flags.h; a non-zero word counts as flagged).
  // REQUIRES: the four spans have equal sizes.
  void Add(std::span<const double> primary_hz, std::span<const double> shadow_hz,
           std::span<const std::uint32_t> primary_flags,
           std::span<const std::uint32_t> shadow_flags);

  // Samples added since the last TakeSums().
  std::int64_t pending_samples() const { return sums_.samples; }
  // Returns the sums since the last call and zeroes them; the Allan blocks
  // in progress carry on, so the deltas add up to the whole stream's sums.
  ComparisonSums TakeSums();

 private:
  ComparisonSums sums_;
  AllanAccumulator primary_allan_;
  AllanAccumulator shadow_allan_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_METRICS_SERIES_COMPARISON_H_
