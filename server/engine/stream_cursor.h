#ifndef GYROCOMP_SERVER_ENGINE_STREAM_CURSOR_H_
#define GYROCOMP_SERVER_ENGINE_STREAM_CURSOR_H_

#include <cstdint>
#include <string>

#include "absl/status/status.h"
#include "core/live/record_cursor.h"
#include "server/engine/sample_batch.h"
#include "server/engine/stream_limits.h"

namespace gyrocomp {

// The server's per-call limits on top of the one batch check
// (core/live/record_cursor.h RecordCursor, shared with LocalCompensator):
// every stream (Train, Compensate, Evaluate) passes its batches through one.
//
// Accept() returns OK and advances, or an error naming the record and the
// sample index within the record, and leaves the cursor unchanged:
// RecordCursor's errors (INVALID_ARGUMENT for a bad batch,
// FAILED_PRECONDITION for a period mismatch when a PeriodCheck is given),
// and RESOURCE_EXHAUSTED for a batch, record count or sample count over the
// limits (the sample total only when limit_total_samples).
//
// Not thread-safe: one per stream.
class StreamCursor {
 public:
  StreamCursor(const StreamLimits& limits, bool limit_total_samples, PeriodCheck period = {});

  using Step = RecordCursor::Step;
  absl::Status Accept(const SampleBatchView& batch, Step* step);

  // Records begun so far, and samples accepted in all of them.
  std::int64_t num_records() const { return records_.num_records(); }
  std::int64_t total_samples() const { return total_samples_; }
  // Samples of the current record so far.
  std::int64_t record_samples() const { return records_.record_samples(); }
  // "record 2 ("bench-7")" for messages; the current record.
  std::string RecordLabel() const { return records_.RecordLabel(); }

 private:
  StreamLimits limits_;
  bool limit_total_samples_;
  RecordCursor records_;
  std::int64_t total_samples_ = 0;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_STREAM_CURSOR_H_
