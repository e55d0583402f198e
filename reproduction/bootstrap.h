#ifndef GYROCOMP_REPRODUCTION_BOOTSTRAP_H_
#define GYROCOMP_REPRODUCTION_BOOTSTRAP_H_

#include <cstdint>
#include <vector>

namespace gyrocomp {

// A median with its percentile-bootstrap 95 % interval.
struct MedianInterval {
  double median = 0.0;
  double lo = 0.0;  // 2.5th percentile of the resampled medians
  double hi = 0.0;  // 97.5th percentile
};

// The median of `values` (the mean of the two middle ones for an even
// count) and its bootstrap interval: `resamples` draws of values.size()
// values with replacement (std::mt19937_64 from `seed`, an index drawn as
// the 64-bit output modulo the count), each draw's median, and their
// empirical 2.5 % / 97.5 % quantiles (nearest rank). Deterministic. An empty
// input gives zeros; one value gives that value three times.
MedianInterval BootstrapMedian(const std::vector<double>& values, int resamples = 2000,
                               std::uint64_t seed = 15);

// The median as above. REQUIRES: non-empty.
double Median(std::vector<double> values);

}  // namespace gyrocomp

#endif  // GYROCOMP_REPRODUCTION_BOOTSTRAP_H_
