#ifndef GYROCOMP_SERVER_ENGINE_RECORD_ASSEMBLER_H_
#define GYROCOMP_SERVER_ENGINE_RECORD_ASSEMBLER_H_

#include <vector>

#include "absl/status/statusor.h"
#include "core/data/record.h"
#include "server/engine/sample_batch.h"
#include "server/engine/stream_cursor.h"
#include "server/engine/stream_limits.h"

namespace gyrocomp {

// Collects the batches of a Train or Evaluate stream into whole records,
// checking each batch with a StreamCursor (see its errors) as it arrives.
// Records without a name are called "record N".
//
// Not thread-safe: one per stream.
class RecordAssembler {
 public:
  explicit RecordAssembler(const StreamLimits& limits);

  absl::Status Add(const SampleBatchView& batch);

  // Ends the stream. INVALID_ARGUMENT when no record arrived or a record has
  // fewer than min_samples_per_record samples (naming the record).
  absl::StatusOr<std::vector<Record>> Finish(std::size_t min_samples_per_record) &&;

  std::int64_t num_records() const { return cursor_.num_records(); }
  std::int64_t total_samples() const { return cursor_.total_samples(); }

 private:
  StreamCursor cursor_;
  std::vector<Record> records_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_RECORD_ASSEMBLER_H_
