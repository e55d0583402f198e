#include "core/metrics/allan.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"

namespace gyrocomp {
namespace {

// S[0] = 0, S[k] = Σ_{i<k} (y_i - ȳ). Removing the mean first keeps the sums
// small, and long double (64-bit mantissa on x86-64) keeps the digits that
// the differences of sums below would otherwise cancel.
std::vector<long double> PrefixSums(std::span<const double> values) {
  long double mean = 0.0L;
  for (double v : values) mean += v;
  mean /= static_cast<long double>(values.size());
  std::vector<long double> sums(values.size() + 1);
  sums[0] = 0.0L;
  for (std::size_t i = 0; i < values.size(); ++i) {
    sums[i + 1] = sums[i] + (static_cast<long double>(values[i]) - mean);
  }
  return sums;
}

// Overlapping AVAR from prefix sums: the inner sum
// Σ_{i=j}^{j+m-1} (y_{i+m} - y_i) = S[j+2m] - 2 S[j+m] + S[j].
double OverlappingAvar(const std::vector<long double>& sums, std::size_t m) {
  const std::size_t n = sums.size() - 1;
  const std::size_t terms = n - 2 * m + 1;
  long double total = 0.0L;
  for (std::size_t j = 0; j < terms; ++j) {
    const long double d = sums[j + 2 * m] - 2.0L * sums[j + m] + sums[j];
    total += d * d;
  }
  const long double mm = static_cast<long double>(m);
  return static_cast<double>(total / (2.0L * mm * mm * static_cast<long double>(terms)));
}

absl::Status CheckFactor(int m) {
  if (m >= 1) return absl::OkStatus();
  return absl::InvalidArgumentError(absl::StrCat("averaging factor m is ", m, ", must be >= 1"));
}

}  // namespace

absl::StatusOr<double> AllanDeviation(std::span<const double> values, int m) {
  if (absl::Status s = CheckFactor(m); !s.ok()) return s;
  const auto mu = static_cast<std::size_t>(m);
  const std::size_t blocks = values.size() / mu;
  if (blocks < 2) {
    return absl::OutOfRangeError(absl::StrCat("Allan deviation at m = ", m, " needs at least ",
                                              2 * mu, " values, got ", values.size()));
  }
  const std::vector<long double> sums = PrefixSums(values);
  // ȳ_{k+1} - ȳ_k = (S[(k+2)m] - 2 S[(k+1)m] + S[km]) / m
  long double total = 0.0L;
  for (std::size_t k = 0; k + 1 < blocks; ++k) {
    const long double d = sums[(k + 2) * mu] - 2.0L * sums[(k + 1) * mu] + sums[k * mu];
    total += d * d;
  }
  const long double mm = static_cast<long double>(m);
  const long double avar = total / (mm * mm) / (2.0L * static_cast<long double>(blocks - 1));
  return std::sqrt(static_cast<double>(avar));
}

absl::StatusOr<double> OverlappingAllanDeviation(std::span<const double> values, int m) {
  if (absl::Status s = CheckFactor(m); !s.ok()) return s;
  const auto mu = static_cast<std::size_t>(m);
  if (values.size() < 2 * mu + 1) {
    return absl::OutOfRangeError(absl::StrCat("overlapping Allan deviation at m = ", m,
                                              " needs at least ", 2 * mu + 1, " values, got ",
                                              values.size()));
  }
  return std::sqrt(OverlappingAvar(PrefixSums(values), mu));
}

std::vector<int> OctaveTauGrid(std::size_t num_values) {
  std::vector<int> factors;
  for (std::size_t m = 1; num_values >= 2 * m + 1; m *= 2) {
    factors.push_back(static_cast<int>(m));
  }
  return factors;
}

std::vector<AllanPoint> OverlappingAllanCurve(std::span<const double> values,
                                              double sample_period_s) {
  std::vector<AllanPoint> curve;
  const std::vector<int> factors = OctaveTauGrid(values.size());
  if (factors.empty()) return curve;
  const std::vector<long double> sums = PrefixSums(values);
  curve.reserve(factors.size());
  for (int m : factors) {
    const auto mu = static_cast<std::size_t>(m);
    AllanPoint point;
    point.averaging_factor = m;
    point.tau_s = m * sample_period_s;
    point.adev_hz = std::sqrt(OverlappingAvar(sums, mu));
    point.num_terms = static_cast<std::int64_t>(values.size() - 2 * mu + 1);
    curve.push_back(point);
  }
  return curve;
}

}  // namespace gyrocomp
