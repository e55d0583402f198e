#include "core/live/record_cursor.h"

#include <algorithm>
#include <cmath>
#include <string_view>
#include <utility>

#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"

namespace gyrocomp {
namespace {

constexpr std::size_t kMaxShownName = 64;

// A finite check that names the first bad sample of one column.
absl::Status CheckFinite(std::span<const double> values, absl::string_view field,
                         const std::string& label, std::int64_t first_sample) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      return absl::InvalidArgumentError(
          absl::StrCat(label, ", sample ", first_sample + static_cast<std::int64_t>(i), ": ", field,
                       " is ", std::isnan(values[i]) ? "NaN" : "infinite"));
    }
  }
  return absl::OkStatus();
}

absl::string_view ShownName(std::string_view name) {
  return absl::string_view(name.data(), std::min(name.size(), kMaxShownName));
}

}  // namespace

std::string RecordLabel(std::int64_t index, std::string_view name) {
  if (name.empty()) return absl::StrCat("record ", index);
  return absl::StrCat("record ", index, " (\"", absl::CHexEscape(ShownName(name)), "\")");
}

RecordCursor::RecordCursor(PeriodCheck period) : period_(std::move(period)) {}

std::string RecordCursor::RecordLabel() const {
  return gyrocomp::RecordLabel(num_records_ - 1, record_name_);
}

std::string RecordCursor::LabelFor(const BatchView& batch) const {
  const bool starts = batch.record_index != num_records_ - 1;
  if (starts) return gyrocomp::RecordLabel(batch.record_index, batch.record_name);
  return gyrocomp::RecordLabel(batch.record_index, record_name_);
}

std::int64_t RecordCursor::FirstSampleOf(const BatchView& batch) const {
  return batch.record_index != num_records_ - 1 ? 0 : record_samples_;
}

absl::Status RecordCursor::CheckPeriod(const BatchView& batch, const std::string& label,
                                       std::int64_t first, double* spacings) const {
  const std::int64_t n = static_cast<std::int64_t>(batch.size());
  if (period_.model_period_s <= 0.0 || period_.allow_mismatch) return absl::OkStatus();
  const double model = period_.model_period_s;
  for (std::int64_t i = 0; i < n; ++i) {
    const std::int64_t s = first + i;  // sample index within the record
    if (s == 0) continue;
    const double prev = i > 0 ? batch.t_s[static_cast<std::size_t>(i - 1)] : last_t_s_;
    const double spacing = batch.t_s[static_cast<std::size_t>(i)] - prev;
    if (s > kPeriodProbeSpacings) {
      // Established: a longer spacing is a gap (bridged by the live path),
      // one under half a period means the bench changed its rate.
      if (spacing < 0.5 * model) {
        return absl::FailedPreconditionError(absl::StrCat(
            label, ", sample ", s, ": spacing ", spacing, " s is under half the ", model,
            " s period of ",
            period_.model_label.empty() ? std::string("the model") : period_.model_label,
            " (the sample period changed mid-record); start a new stream at the model's period"));
      }
      continue;
    }
    spacings[s - 1] = spacing;
    if (s < kPeriodProbeSpacings) continue;
    double sorted[kPeriodProbeSpacings];
    std::copy(spacings, spacings + kPeriodProbeSpacings, sorted);
    std::sort(sorted, sorted + kPeriodProbeSpacings);
    const double period = sorted[kPeriodProbeSpacings / 2];
    if (std::fabs(period - model) > period_.tolerance * model) {
      return absl::FailedPreconditionError(absl::StrCat(
          label, ", sample ", s, ": sample period ", period, " s (median of the first ",
          kPeriodProbeSpacings, " spacings) differs from the ", model, " s of ",
          period_.model_label.empty() ? std::string("the model") : period_.model_label,
          " by more than ", 100.0 * period_.tolerance, " %; average the samples into ", model,
          " s blocks, train a model at this period, or set allow_period_mismatch"));
    }
  }
  return absl::OkStatus();
}

absl::Status RecordCursor::Accept(const BatchView& batch, Step* step) {
  const std::int64_t current = num_records_ - 1;  // -1 before the first batch
  const std::int64_t index = batch.record_index;
  const bool starts = index != current;
  if (index != current && index != current + 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        "batch has record_index ", index, " but the stream is at ",
        current < 0
            ? std::string("its start (expected 0)")
            : absl::StrCat("record ", current, " (expected ", current, " or ", current + 1, ")")));
  }
  const std::string label = LabelFor(batch);
  const std::int64_t first = starts ? 0 : record_samples_;
  const std::size_t n = batch.size();

  if (n == 0) {
    return absl::InvalidArgumentError(absl::StrCat(label, ", sample ", first,
                                                   ": empty batch (no samples)",
                                                   starts ? " (an empty record)" : ""));
  }
  auto length_error = [&](absl::string_view field, std::size_t got) {
    return absl::InvalidArgumentError(absl::StrCat(label, ", sample ", first, ": ", field, " has ",
                                                   got, " values but t_s has ", n,
                                                   " (batch columns differ in length)"));
  };
  if (batch.bias_hz.size() != n) return length_error("bias_hz", batch.bias_hz.size());
  if (batch.intensity_v.size() != n) return length_error("intensity_v", batch.intensity_v.size());
  if (!batch.temperature_c.empty() && batch.temperature_c.size() != n) {
    return length_error("temperature_c", batch.temperature_c.size());
  }
  if (!batch.current_ma.empty() && batch.current_ma.size() != n) {
    return length_error("current_ma", batch.current_ma.size());
  }
  if (auto s = CheckFinite(batch.t_s, "t_s", label, first); !s.ok()) return s;
  if (auto s = CheckFinite(batch.bias_hz, "bias_hz", label, first); !s.ok()) return s;
  if (auto s = CheckFinite(batch.intensity_v, "intensity_v", label, first); !s.ok()) return s;
  if (auto s = CheckFinite(batch.temperature_c, "temperature_c", label, first); !s.ok()) return s;
  if (auto s = CheckFinite(batch.current_ma, "current_ma", label, first); !s.ok()) return s;
  double prev = starts ? 0.0 : last_t_s_;
  for (std::size_t i = 0; i < n; ++i) {
    const bool has_prev = !starts || i > 0;
    if (has_prev && !(batch.t_s[i] > prev)) {
      return absl::InvalidArgumentError(
          absl::StrCat(label, ", sample ", first + static_cast<std::int64_t>(i), ": t_s ",
                       batch.t_s[i], " does not increase (previous sample at ", prev, ")"));
    }
    prev = batch.t_s[i];
  }
  double spacings[kPeriodProbeSpacings];
  std::copy(spacings_, spacings_ + kPeriodProbeSpacings, spacings);
  if (auto s = CheckPeriod(batch, label, first, spacings); !s.ok()) return s;

  if (starts) {
    num_records_ = index + 1;
    record_samples_ = 0;
    record_name_ = std::string(ShownName(batch.record_name));
  }
  std::copy(spacings, spacings + kPeriodProbeSpacings, spacings_);
  record_samples_ += static_cast<std::int64_t>(n);
  last_t_s_ = batch.t_s[n - 1];
  if (step != nullptr) {
    step->starts_record = starts;
    step->first_sample = first;
  }
  return absl::OkStatus();
}

}  // namespace gyrocomp
