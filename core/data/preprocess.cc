#include "core/data/preprocess.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "core/data/record.h"

namespace gyrocomp {
namespace {

// Median of buffer[0..n) (reorders it). n >= 1. For even n, the mean of the
// two middle values.
double MedianInPlace(double* buffer, std::size_t n) {
  double* middle = buffer + n / 2;
  std::nth_element(buffer, middle, buffer + n);
  if (n % 2 == 1) return *middle;
  // After nth_element the lower half holds the n/2 smallest values.
  const double lower = *std::max_element(buffer, middle);
  return 0.5 * (lower + *middle);
}

std::vector<double> AverageBlocks(const std::vector<double>& values,
                                  std::size_t factor, std::size_t blocks) {
  std::vector<double> out(blocks);
  for (std::size_t k = 0; k < blocks; ++k) {
    double sum = 0.0;
    for (std::size_t j = 0; j < factor; ++j) sum += values[k * factor + j];
    out[k] = sum / static_cast<double>(factor);
  }
  return out;
}

}  // namespace

int HampelFilter(std::vector<double>& values, int half_window,
                 double threshold) {
  const std::size_t n = values.size();
  const auto h = static_cast<std::size_t>(half_window);
  const std::vector<double> input = values;  // windows see unfiltered data
  std::vector<double> window(2 * h + 1);
  constexpr double kMadToSigma = 1.4826;
  int replaced = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t begin = i >= h ? i - h : 0;
    const std::size_t end = std::min(n, i + h + 1);
    const std::size_t size = end - begin;
    std::copy(input.begin() + static_cast<std::ptrdiff_t>(begin),
              input.begin() + static_cast<std::ptrdiff_t>(end), window.begin());
    const double median = MedianInPlace(window.data(), size);
    for (std::size_t j = 0; j < size; ++j) {
      window[j] = std::abs(input[begin + j] - median);
    }
    const double mad = MedianInPlace(window.data(), size);
    if (std::abs(input[i] - median) > threshold * kMadToSigma * mad) {
      values[i] = median;
      ++replaced;
    }
  }
  return replaced;
}

Record BlockAverage(const Record& record, int factor) {
  if (factor == 1) return record;
  const auto f = static_cast<std::size_t>(factor);
  const std::size_t blocks = record.size() / f;
  Record out;
  out.name = record.name;
  out.t_s = AverageBlocks(record.t_s, f, blocks);
  out.bias_hz = AverageBlocks(record.bias_hz, f, blocks);
  out.intensity_v = AverageBlocks(record.intensity_v, f, blocks);
  if (!record.temperature_c.empty()) {
    out.temperature_c = AverageBlocks(record.temperature_c, f, blocks);
  }
  if (!record.current_ma.empty()) {
    out.current_ma = AverageBlocks(record.current_ma, f, blocks);
  }
  return out;
}

absl::StatusOr<Record> Preprocess(const Record& record,
                                  const PreprocessOptions& options,
                                  PreprocessReport* report) {
  if (options.deglitch) {
    if (options.hampel_half_window < 1 ||
        options.hampel_half_window > kMaxHampelHalfWindow) {
      return absl::InvalidArgumentError(
          absl::StrCat("hampel_half_window is ", options.hampel_half_window,
                       ", must be in [1, ", kMaxHampelHalfWindow, "]"));
    }
    if (!std::isfinite(options.hampel_threshold) ||
        options.hampel_threshold <= 0.0) {
      return absl::InvalidArgumentError(
          absl::StrCat("hampel_threshold is ", options.hampel_threshold,
                       ", must be finite and > 0"));
    }
  }
  if (options.average_factor < 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        "average_factor is ", options.average_factor, ", must be >= 1"));
  }
  if (record.size() < static_cast<std::size_t>(options.average_factor)) {
    return absl::InvalidArgumentError(
        absl::StrCat("record '", record.name, "': ", record.size(),
                     " samples, fewer than one averaging block of ",
                     options.average_factor));
  }
  PreprocessReport counts;
  Record deglitched = record;
  if (options.deglitch) {
    counts.bias_replaced =
        HampelFilter(deglitched.bias_hz, options.hampel_half_window,
                     options.hampel_threshold);
    counts.intensity_replaced =
        HampelFilter(deglitched.intensity_v, options.hampel_half_window,
                     options.hampel_threshold);
  }
  if (report != nullptr) *report = counts;
  if (options.average_factor == 1) return deglitched;
  return BlockAverage(deglitched, options.average_factor);
}

}  // namespace gyrocomp
