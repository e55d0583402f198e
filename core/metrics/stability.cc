#include "core/metrics/stability.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "core/metrics/statistics.h"

namespace gyrocomp {

absl::StatusOr<BiasStabilityResult> BiasStability(std::span<const double> values,
                                                  double sample_period_s, double averaging_s) {
  if (!(std::isfinite(sample_period_s) && sample_period_s > 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("sample_period_s is ", sample_period_s, ", must be finite and > 0"));
  }
  if (!(std::isfinite(averaging_s) && averaging_s > 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("averaging_s is ", averaging_s, ", must be finite and > 0"));
  }
  const double samples = std::round(averaging_s / sample_period_s);
  if (samples < 1.0) {
    return absl::InvalidArgumentError(absl::StrCat("averaging_s ", averaging_s,
                                                   " is shorter than half the sample period ",
                                                   sample_period_s, " s"));
  }
  if (samples > static_cast<double>(values.size()) / 2.0) {
    return absl::OutOfRangeError(absl::StrCat(values.size(), " samples of ", sample_period_s,
                                              " s are fewer than two blocks of ", averaging_s,
                                              " s"));
  }
  const auto m = static_cast<std::size_t>(samples);
  const std::size_t blocks = values.size() / m;
  std::vector<double> means(blocks);
  for (std::size_t k = 0; k < blocks; ++k) {
    means[k] = Mean(values.subspan(k * m, m));
  }
  BiasStabilityResult result;
  result.stability_hz = StdDev(means);
  result.samples_per_block = static_cast<int>(m);
  result.averaging_s = static_cast<double>(m) * sample_period_s;
  result.num_blocks = static_cast<std::int64_t>(blocks);
  return result;
}

}  // namespace gyrocomp
