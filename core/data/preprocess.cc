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

// Median of a sorted window; for an even size, the mean of the two middle
// values.
double SortedMedian(const std::vector<double>& sorted) {
  const std::size_t n = sorted.size();
  if (n % 2 == 1) return sorted[n / 2];
  return 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
}

// Median of |sorted[j] - median| without sorting the deviations: left of the
// median they grow leftwards, right of it rightwards, so merging the two runs
// outwards from the median yields them in increasing order.
double SortedMad(const std::vector<double>& sorted, double median) {
  const std::size_t n = sorted.size();
  auto right = static_cast<std::size_t>(std::lower_bound(sorted.begin(), sorted.end(), median) -
                                        sorted.begin());
  std::size_t left = right;  // sorted[left - 1] is the next one to the left
  double previous = 0.0;
  double current = 0.0;
  for (std::size_t k = 0; k <= n / 2; ++k) {
    previous = current;
    if (left > 0 && (right >= n || median - sorted[left - 1] <= sorted[right] - median)) {
      current = median - sorted[--left];
    } else {
      current = sorted[right++] - median;
    }
  }
  return n % 2 == 1 ? current : 0.5 * (previous + current);
}

void InsertSorted(std::vector<double>& sorted, double value) {
  sorted.insert(std::upper_bound(sorted.begin(), sorted.end(), value), value);
}

void EraseSorted(std::vector<double>& sorted, double value) {
  sorted.erase(std::lower_bound(sorted.begin(), sorted.end(), value));
}

std::vector<double> AverageBlocks(const std::vector<double>& values, std::size_t factor,
                                  std::size_t blocks) {
  std::vector<double> out(blocks);
  for (std::size_t k = 0; k < blocks; ++k) {
    double sum = 0.0;
    for (std::size_t j = 0; j < factor; ++j) sum += values[k * factor + j];
    out[k] = sum / static_cast<double>(factor);
  }
  return out;
}

}  // namespace

int HampelFilter(std::vector<double>& values, int half_window, double threshold) {
  const std::size_t n = values.size();
  const auto h = static_cast<std::size_t>(half_window);
  const std::vector<double> input = values;  // windows see unfiltered data
  // The window [i - h, i + h] ∩ [0, n), kept sorted as it slides: one
  // insertion and one removal per sample, O(h) each.
  std::vector<double> window;
  window.reserve(2 * h + 1);
  for (std::size_t j = 0; j < std::min(n, h); ++j) InsertSorted(window, input[j]);
  constexpr double kMadToSigma = 1.4826;
  int replaced = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i + h < n) InsertSorted(window, input[i + h]);
    if (i > h) EraseSorted(window, input[i - h - 1]);
    const double median = SortedMedian(window);
    const double mad = SortedMad(window, median);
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

absl::StatusOr<Record> Preprocess(const Record& record, const PreprocessOptions& options,
                                  PreprocessReport* report) {
  if (options.deglitch) {
    if (options.hampel_half_window < 1 || options.hampel_half_window > kMaxHampelHalfWindow) {
      return absl::InvalidArgumentError(
          absl::StrCat("hampel_half_window is ", options.hampel_half_window, ", must be in [1, ",
                       kMaxHampelHalfWindow, "]"));
    }
    if (!std::isfinite(options.hampel_threshold) || options.hampel_threshold <= 0.0) {
      return absl::InvalidArgumentError(absl::StrCat(
          "hampel_threshold is ", options.hampel_threshold, ", must be finite and > 0"));
    }
  }
  if (options.average_factor < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("average_factor is ", options.average_factor, ", must be >= 1"));
  }
  if (record.size() < static_cast<std::size_t>(options.average_factor)) {
    return absl::InvalidArgumentError(absl::StrCat("record '", record.name, "': ", record.size(),
                                                   " samples, fewer than one averaging block of ",
                                                   options.average_factor));
  }
  PreprocessReport counts;
  Record deglitched = record;
  if (options.deglitch) {
    counts.bias_replaced =
        HampelFilter(deglitched.bias_hz, options.hampel_half_window, options.hampel_threshold);
    counts.intensity_replaced =
        HampelFilter(deglitched.intensity_v, options.hampel_half_window, options.hampel_threshold);
  }
  if (report != nullptr) *report = counts;
  if (options.average_factor == 1) return deglitched;
  return BlockAverage(deglitched, options.average_factor);
}

}  // namespace gyrocomp
