#include "core/metrics/allan_accumulator.h"

#include <cmath>
#include <cstdint>
#include <optional>

namespace gyrocomp {

void AllanSums::Add(const AllanSums& other) {
  for (int k = 0; k < kAllanOctaves; ++k) {
    sum_sq_diff[k] += other.sum_sq_diff[k];
    num_diffs[k] += other.num_diffs[k];
  }
}

std::optional<double> AllanSums::Deviation(int octave) const {
  if (num_diffs[octave] == 0) return std::nullopt;
  return std::sqrt(sum_sq_diff[octave] / (2.0 * static_cast<double>(num_diffs[octave])));
}

void AllanAccumulator::StartRecord() {
  samples_ = 0;
  block_sum_.fill(0.0);
}

void AllanAccumulator::Add(double value) {
  ++samples_;
  // Block k (2^k samples) is the sum of two blocks k-1: each completed block
  // carries its sum one octave up, so a sample costs two steps on average
  // (pairwise sums, too, which lose fewer digits than a running sum).
  double carry = value;
  for (int k = 0; k < kAllanOctaves; ++k) {
    const std::int64_t m = std::int64_t{1} << k;
    if (k > 0) {
      block_sum_[k] += carry;
      if ((samples_ & (m - 1)) != 0) return;  // block k not complete yet
      carry = block_sum_[k];
      block_sum_[k] = 0.0;
    }
    const double mean = carry / static_cast<double>(m);
    // The first complete block of the record ends at samples_ == m.
    if (samples_ > m) {
      const double d = mean - previous_mean_[k];
      sums_.sum_sq_diff[k] += d * d;
      ++sums_.num_diffs[k];
    }
    previous_mean_[k] = mean;
  }
}

AllanSums AllanAccumulator::TakeSums() {
  AllanSums taken = sums_;
  sums_ = AllanSums();
  return taken;
}

}  // namespace gyrocomp
