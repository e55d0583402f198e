#include "core/data/record.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "core/data/format_double.h"

namespace gyrocomp {
namespace {

const char* NonFiniteName(double value) {
  if (std::isnan(value)) return "NaN";
  return value > 0 ? "+Inf" : "-Inf";
}

absl::Status CheckLength(const Record& record, const std::vector<double>& column,
                         const char* column_name) {
  if (column.size() == record.t_s.size()) return absl::OkStatus();
  return absl::InvalidArgumentError(absl::StrCat("record '", record.name, "': ", column_name,
                                                 " has ", column.size(), " samples but t_s has ",
                                                 record.t_s.size()));
}

}  // namespace

absl::Status ValidateRecord(const Record& record, std::size_t min_samples) {
  if (absl::Status s = CheckLength(record, record.bias_hz, "bias_hz"); !s.ok()) {
    return s;
  }
  if (absl::Status s = CheckLength(record, record.intensity_v, "intensity_v"); !s.ok()) {
    return s;
  }
  if (!record.temperature_c.empty()) {
    if (absl::Status s = CheckLength(record, record.temperature_c, "temperature_c"); !s.ok()) {
      return s;
    }
  }
  if (!record.current_ma.empty()) {
    if (absl::Status s = CheckLength(record, record.current_ma, "current_ma"); !s.ok()) {
      return s;
    }
  }
  if (record.size() < min_samples) {
    return absl::InvalidArgumentError(absl::StrCat("record '", record.name, "': ", record.size(),
                                                   " samples, at least ", min_samples,
                                                   " required"));
  }
  struct Column {
    const std::vector<double>* values;
    const char* name;
  };
  const Column columns[] = {{&record.t_s, "t_s"},
                            {&record.bias_hz, "bias_hz"},
                            {&record.intensity_v, "intensity_v"},
                            {&record.temperature_c, "temperature_c"},
                            {&record.current_ma, "current_ma"}};
  // Sample-major so the earliest bad sample is the one reported.
  for (std::size_t i = 0; i < record.size(); ++i) {
    for (const Column& column : columns) {
      if (column.values->empty()) continue;  // optional, not measured
      const double value = (*column.values)[i];
      if (!std::isfinite(value)) {
        return absl::InvalidArgumentError(absl::StrCat("record '", record.name, "', sample ", i,
                                                       ": ", column.name, " is ",
                                                       NonFiniteName(value)));
      }
    }
    if (i > 0 && !(record.t_s[i] > record.t_s[i - 1])) {
      return absl::InvalidArgumentError(absl::StrCat(
          "record '", record.name, "', sample ", i, ": t_s ", FormatDouble(record.t_s[i]),
          " is not greater than the previous sample's ", FormatDouble(record.t_s[i - 1])));
    }
  }
  return absl::OkStatus();
}

double MedianSamplePeriod(const Record& record) {
  std::vector<double> spacing;
  spacing.reserve(record.size() - 1);
  for (std::size_t t = 1; t < record.size(); ++t)
    spacing.push_back(record.t_s[t] - record.t_s[t - 1]);
  const auto mid = spacing.begin() + static_cast<std::ptrdiff_t>(spacing.size() / 2);
  std::nth_element(spacing.begin(), mid, spacing.end());
  return *mid;
}

}  // namespace gyrocomp
