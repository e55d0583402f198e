#include "core/data/normaliser.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "core/data/format_double.h"
#include "core/data/record.h"

namespace gyrocomp {

absl::StatusOr<Normaliser> Normaliser::Fit(const std::vector<Record>& records) {
  Normaliser n;
  bool any = false;
  for (const Record& record : records) {
    if (record.bias_hz.empty() || record.intensity_v.empty()) continue;
    const auto [bias_min, bias_max] =
        std::minmax_element(record.bias_hz.begin(), record.bias_hz.end());
    const auto [intensity_min, intensity_max] =
        std::minmax_element(record.intensity_v.begin(), record.intensity_v.end());
    if (!any) {
      n.bias_min_hz = *bias_min;
      n.bias_max_hz = *bias_max;
      n.intensity_min_v = *intensity_min;
      n.intensity_max_v = *intensity_max;
      any = true;
      continue;
    }
    n.bias_min_hz = std::min(n.bias_min_hz, *bias_min);
    n.bias_max_hz = std::max(n.bias_max_hz, *bias_max);
    n.intensity_min_v = std::min(n.intensity_min_v, *intensity_min);
    n.intensity_max_v = std::max(n.intensity_max_v, *intensity_max);
  }
  if (!any) {
    return absl::InvalidArgumentError("cannot fit the normaliser: no samples");
  }
  // A span that is zero (or not finite) would divide by zero later.
  if (!(std::isfinite(n.bias_span_hz()) && n.bias_span_hz() > 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("cannot fit the normaliser: bias_hz is constant (",
                     FormatDouble(n.bias_min_hz), " Hz) or not finite over all records"));
  }
  if (!(std::isfinite(n.intensity_span_v()) && n.intensity_span_v() > 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("cannot fit the normaliser: intensity_v is constant (",
                     FormatDouble(n.intensity_min_v), " V) or not finite over all records"));
  }
  return n;
}

}  // namespace gyrocomp
