#ifndef GYROCOMP_SERVER_ENGINE_STREAM_CURSOR_H_
#define GYROCOMP_SERVER_ENGINE_STREAM_CURSOR_H_

#include <cstdint>
#include <string>

#include "absl/status/status.h"
#include "server/engine/sample_batch.h"
#include "server/engine/stream_limits.h"

namespace gyrocomp {

// Checks the batches of one stream in order and tracks where the stream is:
// which record, how many samples it has had, the last sample time. Every
// stream (Train, Compensate, Evaluate) passes its batches through one.
//
// Accept() returns OK and advances, or an error naming the record and the
// sample index within the record, and leaves the cursor unchanged:
//   INVALID_ARGUMENT  record index that is neither the current nor the next
//                     one; an empty batch (an empty record); columns of
//                     different lengths; NaN or Inf; t_s not strictly
//                     increasing (also across batches of one record).
//   RESOURCE_EXHAUSTED  a batch, record count or sample count over the
//                     limits (the sample total only when count_samples).
//
// Not thread-safe: one per stream.
class StreamCursor {
 public:
  StreamCursor(const StreamLimits& limits, bool limit_total_samples);

  struct Step {
    bool starts_record = false;  // the batch began a new record
    std::int64_t first_sample = 0;  // index within its record of sample 0
  };
  absl::Status Accept(const SampleBatchView& batch, Step* step);

  // Records begun so far, and samples accepted in all of them.
  std::int64_t num_records() const { return num_records_; }
  std::int64_t total_samples() const { return total_samples_; }
  // Samples of the current record so far.
  std::int64_t record_samples() const { return record_samples_; }
  // "record 2 ('bench-7')" for messages; the current record by default.
  std::string RecordLabel() const;

 private:
  std::string Label(std::int64_t index, const std::string& name) const;

  StreamLimits limits_;
  bool limit_total_samples_;
  std::int64_t num_records_ = 0;   // current record index + 1
  std::int64_t record_samples_ = 0;
  std::int64_t total_samples_ = 0;
  double last_t_s_ = 0.0;
  std::string record_name_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_STREAM_CURSOR_H_
