#include "core/metrics/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

namespace gyrocomp {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

double Mean(std::span<const double> values) {
  if (values.empty()) return kNaN;
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

double Variance(std::span<const double> values) {
  if (values.size() < 2) return kNaN;
  const double mean = Mean(values);
  // Σ (x - mean)^2, plus the compensated-summation correction
  // (Σ (x - mean))^2 / n that removes the rounding error left in `mean`.
  double sum_sq = 0.0;
  double sum = 0.0;
  for (double v : values) {
    const double d = v - mean;
    sum_sq += d * d;
    sum += d;
  }
  const double n = static_cast<double>(values.size());
  return (sum_sq - sum * sum / n) / (n - 1.0);
}

double StdDev(std::span<const double> values) { return std::sqrt(Variance(values)); }

double Rms(std::span<const double> values) {
  if (values.empty()) return kNaN;
  double sum_sq = 0.0;
  for (double v : values) sum_sq += v * v;
  return std::sqrt(sum_sq / static_cast<double>(values.size()));
}

double RobustStd(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  const double median = *mid;
  for (double& v : values) v = std::fabs(v - median);
  std::nth_element(values.begin(), mid, values.end());
  return 1.4826 * *mid;
}

}  // namespace gyrocomp
