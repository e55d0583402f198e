#ifndef GYROCOMP_SERVER_ENGINE_COMPENSATION_SESSION_H_
#define GYROCOMP_SERVER_ENGINE_COMPENSATION_SESSION_H_

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "absl/status/status.h"
#include "core/model/compensator.h"
#include "core/model/model.h"
#include "server/engine/sample_batch.h"
#include "server/engine/stream_cursor.h"
#include "server/engine/stream_limits.h"

namespace gyrocomp {

// The state of one Compensate stream: the model version chosen when the
// stream opened (kept for the stream's life, whatever aliases do meanwhile),
// a StreamingCompensator and a StreamCursor. A batch that starts a new
// record resets the compensation state, so the numbers equal
// CompensateRecord() on each record exactly.
//
// Process() neither locks nor allocates. Not thread-safe: one per stream.
class CompensationSession {
 public:
  CompensationSession(std::string serial, std::int64_t version, std::string resolved_from,
                      std::shared_ptr<const Model> model, const StreamLimits& limits);

  // Checks `batch` (StreamCursor errors: INVALID_ARGUMENT naming record and
  // sample, RESOURCE_EXHAUSTED for a batch over the limit) and writes one
  // output per sample. On error nothing is written and the state is
  // unchanged. REQUIRES: both outputs have batch.size() entries.
  absl::Status Process(const SampleBatchView& batch, std::span<double> compensated_bias_hz,
                       std::span<double> predicted_drift_hz);

  const std::string& serial() const { return serial_; }
  std::int64_t version() const { return version_; }
  // "alias production", "version 3" or "latest".
  const std::string& resolved_from() const { return resolved_from_; }
  const Model& model() const { return compensator_.model(); }
  std::int64_t samples_processed() const { return cursor_.total_samples(); }

 private:
  std::string serial_;
  std::int64_t version_;
  std::string resolved_from_;
  StreamingCompensator compensator_;
  StreamCursor cursor_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_COMPENSATION_SESSION_H_
