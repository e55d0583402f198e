#ifndef GYROCOMP_CORE_METRICS_ALLAN_ACCUMULATOR_H_
#define GYROCOMP_CORE_METRICS_ALLAN_ACCUMULATOR_H_

#include <array>
#include <cstdint>
#include <optional>

namespace gyrocomp {

// The non-overlapping Allan variance of allan.h (AllanDeviation), kept as
// sums that add: for each octave averaging factor m = 2^k,
//   sum_sq_diff[k] = Σ (ȳ_{j+1} - ȳ_j)^2 over consecutive complete blocks
//                    of m samples within one record,
//   num_diffs[k]   = the number of those differences,
// so AVAR(m) = sum_sq_diff[k] / (2 num_diffs[k]), which for one record equals
// AllanDeviation(values, m)^2 (up to rounding). Sums of several records or
// streams add field by field (a pooled estimate over every difference).
inline constexpr int kAllanOctaves = 16;  // m = 1, 2, 4, ..., 2^15

struct AllanSums {
  std::array<double, kAllanOctaves> sum_sq_diff{};
  std::array<std::int64_t, kAllanOctaves> num_diffs{};

  void Add(const AllanSums& other);
  // sqrt(AVAR(2^octave)); nullopt while no difference was seen.
  // REQUIRES: 0 <= octave < kAllanOctaves.
  std::optional<double> Deviation(int octave) const;
};

// Streams samples into AllanSums: O(1) amortised per sample, no
// allocation (two steps per sample on average), state O(kAllanOctaves). Differences never cross
// StartRecord(). Not thread-safe.
class AllanAccumulator {
 public:
  // The next record starts; partial blocks of the last one are dropped (as
  // AllanDeviation drops a partial trailing block).
  void StartRecord();
  // One more sample of the current record (unit of the values).
  void Add(double value);

  const AllanSums& sums() const { return sums_; }
  // Returns the sums since the last call and zeroes them; the blocks in
  // progress carry on.
  AllanSums TakeSums();

 private:
  std::int64_t samples_ = 0;  // in the current record
  std::array<double, kAllanOctaves> block_sum_{};
  std::array<double, kAllanOctaves> previous_mean_{};
  AllanSums sums_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_METRICS_ALLAN_ACCUMULATOR_H_
