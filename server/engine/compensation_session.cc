#include "server/engine/compensation_session.h"

#include <utility>

namespace gyrocomp {

CompensationSession::CompensationSession(std::string serial,
                                         std::int64_t version,
                                         std::string resolved_from,
                                         std::shared_ptr<const Model> model,
                                         const StreamLimits& limits)
    : serial_(std::move(serial)),
      version_(version),
      resolved_from_(std::move(resolved_from)),
      compensator_(std::move(model)),
      cursor_(limits, /*limit_total_samples=*/false) {}

absl::Status CompensationSession::Process(
    const SampleBatchView& batch, std::span<double> compensated_bias_hz,
    std::span<double> predicted_drift_hz) {
  StreamCursor::Step step;
  if (absl::Status s = cursor_.Accept(batch, &step); !s.ok()) return s;
  if (step.starts_record) compensator_.StartRecord();
  compensator_.StepBatch(batch.bias_hz, batch.intensity_v, compensated_bias_hz,
                         predicted_drift_hz);
  return absl::OkStatus();
}

}  // namespace gyrocomp
