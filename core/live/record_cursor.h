#ifndef GYROCOMP_CORE_LIVE_RECORD_CURSOR_H_
#define GYROCOMP_CORE_LIVE_RECORD_CURSOR_H_

#include <cstdint>
#include <string>

#include "absl/status/status.h"
#include "core/live/batch_view.h"

namespace gyrocomp {

// What a stream's records must satisfy besides the sample rules, checked
// once per record on its first spacings.
struct PeriodCheck {
  // The model's sample period, s; 0 disables the check.
  double model_period_s = 0.0;
  // Accept a record whose period differs (the header's
  // allow_period_mismatch): the samples are then compensated as if they
  // came at the model's period.
  bool allow_mismatch = false;
  // Relative tolerance of the period, 1 %.
  double tolerance = 0.01;
  // Model name for messages ("model DILAG-1001").
  std::string model_label;
};

// Spacings a record's period is measured on: the median of the spacings of
// samples 1..kPeriodProbeSpacings, so a single gap or jitter among them does
// not decide it. Checked when the record's sample kPeriodProbeSpacings
// arrives; a shorter record is not checked.
inline constexpr int kPeriodProbeSpacings = 5;

// The one check of sample batches: every stream (server Compensate, Train,
// Evaluate; LocalCompensator::Stream) passes its batches through one, in
// order, and gets the same messages.
//
// Accept() returns OK and advances, or an error naming the record and the
// sample index within the record, and leaves the cursor unchanged:
//   INVALID_ARGUMENT    record index that is neither the current nor the
//                       next one; an empty batch (an empty record); columns
//                       of different lengths; NaN or Inf; t_s not strictly
//                       increasing (also across batches of one record).
//   FAILED_PRECONDITION the record's period (above) differs from the
//                       model's by more than the tolerance, naming both; or,
//                       later in the record, a spacing under half the
//                       model's period (the rate changed mid-record). Not
//                       with allow_mismatch. Longer spacings are gaps, for
//                       the live path to bridge.
//
// Not thread-safe: one per stream. Accept() does not allocate except for
// the record name of a batch that starts a record, and for messages.
class RecordCursor {
 public:
  explicit RecordCursor(PeriodCheck period = {});

  struct Step {
    bool starts_record = false;     // the batch began a new record
    std::int64_t first_sample = 0;  // index within its record of sample 0
  };
  absl::Status Accept(const BatchView& batch, Step* step);

  // Records begun so far (current record index + 1).
  std::int64_t num_records() const { return num_records_; }
  // Samples of the current record so far.
  std::int64_t record_samples() const { return record_samples_; }
  // "record 2 (\"bench-7\")" for messages; the current record.
  std::string RecordLabel() const;
  // The label a batch gets in messages (its record's once it starts one).
  std::string LabelFor(const BatchView& batch) const;
  // Index within its record of the batch's first sample.
  std::int64_t FirstSampleOf(const BatchView& batch) const;

 private:
  absl::Status CheckPeriod(const BatchView& batch, const std::string& label, std::int64_t first,
                           double* spacings) const;

  PeriodCheck period_;
  std::int64_t num_records_ = 0;
  std::int64_t record_samples_ = 0;
  double last_t_s_ = 0.0;
  std::string record_name_;
  // The current record's first spacings (for the period check).
  double spacings_[kPeriodProbeSpacings] = {};
};

// "record 2" or "record 2 (\"bench-7\")", the name C-escaped and cut to 64
// bytes.
std::string RecordLabel(std::int64_t index, std::string_view name);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_LIVE_RECORD_CURSOR_H_
