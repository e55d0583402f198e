#include "server/engine/stream_cursor.h"

#include <cmath>
#include <string_view>

#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"

namespace gyrocomp {
namespace {

constexpr std::size_t kMaxShownName = 64;

// A finite check that names the first bad sample of one column.
absl::Status CheckFinite(std::span<const double> values, absl::string_view field,
                         const std::string& label, std::int64_t first_sample) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      return absl::InvalidArgumentError(
          absl::StrCat(label, ", sample ", first_sample + static_cast<std::int64_t>(i), ": ",
                       field, " is ", std::isnan(values[i]) ? "NaN" : "infinite"));
    }
  }
  return absl::OkStatus();
}

}  // namespace

StreamCursor::StreamCursor(const StreamLimits& limits, bool limit_total_samples)
    : limits_(limits), limit_total_samples_(limit_total_samples) {}

std::string StreamCursor::Label(std::int64_t index, const std::string& name) const {
  if (name.empty()) return absl::StrCat("record ", index);
  return absl::StrCat("record ", index, " (\"", absl::CHexEscape(name), "\")");
}

std::string StreamCursor::RecordLabel() const {
  return Label(num_records_ - 1, record_name_);
}

absl::Status StreamCursor::Accept(const SampleBatchView& batch, Step* step) {
  const std::int64_t current = num_records_ - 1;  // -1 before the first batch
  const std::int64_t index = batch.record_index;
  const bool starts = index != current;
  if (index != current && index != current + 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        "batch has record_index ", index, " but the stream is at ",
        current < 0 ? std::string("its start (expected 0)")
                    : absl::StrCat("record ", current, " (expected ", current, " or ",
                                   current + 1, ")")));
  }
  std::string name = starts ? std::string(batch.record_name.substr(
                                  0, std::min(batch.record_name.size(), kMaxShownName)))
                            : record_name_;
  const std::string label = Label(index, name);
  const std::int64_t first = starts ? 0 : record_samples_;
  const std::size_t n = batch.size();

  if (n == 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        label, ", sample ", first, ": batch has no samples",
        starts ? " (an empty record)" : ""));
  }
  if (static_cast<std::int64_t>(n) > limits_.max_batch_samples) {
    return absl::ResourceExhaustedError(absl::StrCat(
        label, ", sample ", first, ": batch of ", n, " samples exceeds the limit of ",
        limits_.max_batch_samples, " samples per batch"));
  }
  if (starts && index + 1 > limits_.max_records) {
    return absl::ResourceExhaustedError(absl::StrCat(
        label, ": more than ", limits_.max_records, " records in one call"));
  }
  if (limit_total_samples_ && total_samples_ + static_cast<std::int64_t>(n) > limits_.max_samples) {
    return absl::ResourceExhaustedError(absl::StrCat(
        label, ", sample ", first, ": more than ", limits_.max_samples,
        " samples in one call"));
  }
  auto length_error = [&](absl::string_view field, std::size_t got) {
    return absl::InvalidArgumentError(absl::StrCat(
        label, ", sample ", first, ": ", field, " has ", got, " values but t_s has ", n));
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
      return absl::InvalidArgumentError(absl::StrCat(
          label, ", sample ", first + static_cast<std::int64_t>(i), ": t_s ", batch.t_s[i],
          " does not increase (previous sample at ", prev, ")"));
    }
    prev = batch.t_s[i];
  }

  if (starts) {
    num_records_ = index + 1;
    record_samples_ = 0;
    record_name_ = std::move(name);
  }
  record_samples_ += static_cast<std::int64_t>(n);
  total_samples_ += static_cast<std::int64_t>(n);
  last_t_s_ = batch.t_s[n - 1];
  if (step != nullptr) {
    step->starts_record = starts;
    step->first_sample = first;
  }
  return absl::OkStatus();
}

}  // namespace gyrocomp
