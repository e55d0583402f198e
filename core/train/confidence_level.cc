#include "core/train/confidence_level.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace gyrocomp {
namespace {

std::size_t CountAtMost(const std::vector<double>& sorted, double v) {
  return static_cast<std::size_t>(std::upper_bound(sorted.begin(), sorted.end(), v) -
                                  sorted.begin());
}

// Rank ceil(p n) - 1 (at least 0) of n values.
std::size_t QuantileRank(double p, std::size_t n) {
  return static_cast<std::size_t>(std::max(0.0, std::ceil(p * static_cast<double>(n)) - 1.0));
}

// Q_p of the values of `all` (sorted) that are not in `own` (sorted, a
// sub-multiset of all): the smallest all[i] at which at least rank + 1 of
// the others are <= all[i]. REQUIRES: all.size() > own.size().
double QuantileWithout(const std::vector<double>& all, const std::vector<double>& own, double p) {
  const std::size_t need = QuantileRank(p, all.size() - own.size()) + 1;
  std::size_t lo = 0, hi = all.size() - 1;  // others_at_most(all[hi]) >= need
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    const double v = all[mid];
    if (CountAtMost(all, v) - CountAtMost(own, v) >= need) {
      hi = mid;
    } else {
      lo = mid + 1;
    }
  }
  return all[lo];
}

}  // namespace

double CrossValidatedLevel(const std::vector<std::vector<double>>& ratios, double target,
                           double max_level) {
  std::vector<const std::vector<double>*> records;
  std::vector<double> all;
  for (const std::vector<double>& r : ratios) {
    if (r.empty()) continue;
    records.push_back(&r);
    all.insert(all.end(), r.begin(), r.end());
  }
  if (records.size() < 2) return target;
  std::sort(all.begin(), all.end());
  const auto mean_coverage = [&](double p) {
    double sum = 0.0;
    for (const std::vector<double>* own : records) {
      const double scale = QuantileWithout(all, *own, p);
      sum += static_cast<double>(CountAtMost(*own, scale)) / static_cast<double>(own->size());
    }
    return sum / static_cast<double>(records.size());
  };
  if (mean_coverage(target) >= target) return target;
  if (mean_coverage(max_level) < target) return max_level;
  double lo = target, hi = max_level;  // mean_coverage(lo) < target <= mean_coverage(hi)
  while (hi - lo > 1e-6) {
    const double mid = 0.5 * (lo + hi);
    (mean_coverage(mid) >= target ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace gyrocomp
