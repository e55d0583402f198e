#include "server/engine/stream_cursor.h"

#include <utility>

#include "absl/strings/str_cat.h"

namespace gyrocomp {

StreamCursor::StreamCursor(const StreamLimits& limits, bool limit_total_samples, PeriodCheck period)
    : limits_(limits), limit_total_samples_(limit_total_samples), records_(std::move(period)) {}

absl::Status StreamCursor::Accept(const SampleBatchView& batch, Step* step) {
  const std::int64_t current = records_.num_records() - 1;
  const std::int64_t index = batch.record_index;
  const std::size_t n = batch.size();
  // A malformed index or empty batch is the RecordCursor's to report.
  if ((index == current || index == current + 1) && n > 0) {
    const std::string label = records_.LabelFor(batch);
    const std::int64_t first = records_.FirstSampleOf(batch);
    if (static_cast<std::int64_t>(n) > limits_.max_batch_samples) {
      return absl::ResourceExhaustedError(absl::StrCat(
          label, ", sample ", first, ": batch of ", n, " samples exceeds the limit of ",
          limits_.max_batch_samples, " samples per batch"));
    }
    if (index != current && index + 1 > limits_.max_records) {
      return absl::ResourceExhaustedError(
          absl::StrCat(label, ": more than ", limits_.max_records, " records in one call"));
    }
    if (limit_total_samples_ &&
        total_samples_ + static_cast<std::int64_t>(n) > limits_.max_samples) {
      return absl::ResourceExhaustedError(absl::StrCat(
          label, ", sample ", first, ": more than ", limits_.max_samples, " samples in one call"));
    }
  }
  if (absl::Status s = records_.Accept(batch, step); !s.ok()) return s;
  total_samples_ += static_cast<std::int64_t>(n);
  return absl::OkStatus();
}

}  // namespace gyrocomp
