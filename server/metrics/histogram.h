#ifndef GYROCOMP_SERVER_METRICS_HISTOGRAM_H_
#define GYROCOMP_SERVER_METRICS_HISTOGRAM_H_

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

namespace gyrocomp {

// A Prometheus histogram: observation counts in fixed buckets (upper
// bounds, "le"), their sum and count. Observe() takes no lock and does not
// allocate: one relaxed atomic add per bucket hit plus a CAS loop on the
// sum, so it may sit on a per-batch path.
//
// Thread-safe. A Snapshot taken while others observe may be a few
// observations behind in some fields, never torn within one field.
class Histogram {
 public:
  // REQUIRES: upper_bounds strictly increasing and finite; the +Inf bucket
  // is implicit.
  explicit Histogram(std::vector<double> upper_bounds);

  void Observe(double value);

  struct Snapshot {
    std::vector<double> upper_bounds;
    // cumulative[i] = observations <= upper_bounds[i]; one more entry for
    // +Inf, equal to count.
    std::vector<std::uint64_t> cumulative;
    double sum = 0.0;
    std::uint64_t count = 0;
  };
  Snapshot snapshot() const;

  // Bounds for latencies in seconds: 0.1 ms .. 60 s.
  static std::vector<double> LatencyBoundsS();
  // Bounds for training durations in seconds: 10 ms .. 1 h.
  static std::vector<double> DurationBoundsS();

 private:
  const std::vector<double> upper_bounds_;
  // counts_[i]: observations in bucket i (not cumulative); the last one is
  // the +Inf bucket.
  std::unique_ptr<std::atomic<std::uint64_t>[]> counts_;
  std::atomic<double> sum_{0.0};
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_METRICS_HISTOGRAM_H_
