#ifndef GYROCOMP_BENCH_LOADGEN_LATENCY_SUMMARY_H_
#define GYROCOMP_BENCH_LOADGEN_LATENCY_SUMMARY_H_

#include <vector>

namespace gyrocomp::loadgen {

// Percentiles of a set of latencies (seconds), by the nearest-rank method:
// the p-th percentile is the smallest value with at least p % of the values
// at or below it. All zero for an empty set.
struct LatencySummary {
  double p50_s = 0.0;
  double p99_s = 0.0;
  double p999_s = 0.0;
  double max_s = 0.0;
  double mean_s = 0.0;
};

// Sorts `latencies_s` in place.
LatencySummary Summarize(std::vector<double>& latencies_s);

}  // namespace gyrocomp::loadgen

#endif  // GYROCOMP_BENCH_LOADGEN_LATENCY_SUMMARY_H_
