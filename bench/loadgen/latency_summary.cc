#include "bench/loadgen/latency_summary.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace gyrocomp::loadgen {
namespace {

double NearestRank(const std::vector<double>& sorted, double percent) {
  const double rank = std::ceil(percent / 100.0 * static_cast<double>(sorted.size()));
  const std::size_t index = rank < 1.0 ? 0 : static_cast<std::size_t>(rank) - 1;
  return sorted[std::min(index, sorted.size() - 1)];
}

}  // namespace

LatencySummary Summarize(std::vector<double>& latencies_s) {
  LatencySummary out;
  if (latencies_s.empty()) return out;
  std::sort(latencies_s.begin(), latencies_s.end());
  out.p50_s = NearestRank(latencies_s, 50.0);
  out.p99_s = NearestRank(latencies_s, 99.0);
  out.p999_s = NearestRank(latencies_s, 99.9);
  out.max_s = latencies_s.back();
  out.mean_s = std::accumulate(latencies_s.begin(), latencies_s.end(), 0.0) /
               static_cast<double>(latencies_s.size());
  return out;
}

}  // namespace gyrocomp::loadgen
