#ifndef GYROCOMP_SERVER_ENGINE_COMPENSATION_SESSION_H_
#define GYROCOMP_SERVER_ENGINE_COMPENSATION_SESSION_H_

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "core/live/drift_monitor.h"
#include "core/live/live_compensator.h"
#include "core/model/model.h"
#include "server/engine/sample_batch.h"
#include "server/engine/shadow_runner.h"
#include "server/engine/stream_cursor.h"
#include "server/engine/stream_limits.h"

namespace gyrocomp {

// The state of one Compensate stream: the model version chosen when the
// stream opened (kept for the stream's life, whatever aliases do meanwhile),
// the live path (core/live/live_compensator.h: intensity guard, gap
// bridging, compensation) and a StreamCursor that checks every batch,
// including the records' sample period against the model's. A batch that
// starts a new record resets the state, so the numbers equal RunLive() on
// each record exactly (what `gyrocomp score` and Evaluate score).
//
// A DriftMonitor (core/live/drift_monitor.h) watches the answers; the
// alarms it raises or clears wait in TakeAlarmEvents(). With a shadow
// (AttachShadow) every checked batch also runs through the shadow's live
// path (ShadowRunner); the answers stay the primary's, bit for bit.
//
// Process() neither locks nor allocates (with a shadow, a short lock every
// ShadowRunner flush). Not thread-safe: one per stream.
class CompensationSession {
 public:
  // allow_period_mismatch: the header's; records at another period are then
  // compensated one model step per sample, without gap bridging.
  CompensationSession(std::string serial, std::int64_t version, std::string resolved_from,
                      std::shared_ptr<const Model> model, const StreamLimits& limits,
                      bool allow_period_mismatch = false);

  // Checks `batch` (StreamCursor errors: INVALID_ARGUMENT naming record and
  // sample, FAILED_PRECONDITION for a record at another sample period,
  // RESOURCE_EXHAUSTED for a batch over the limit) and writes one output
  // and one flag word (core/live/sample_flags.h) per sample. On error
  // nothing is written and the state is unchanged.
  // drift_sigma_hz gets each answer's confidence (LiveCompensator).
  // REQUIRES: the outputs have batch.size() entries (drift_sigma_hz may be
  // empty, and so may flags without a shadow).
  absl::Status Process(const SampleBatchView& batch, std::span<double> compensated_bias_hz,
                       std::span<double> predicted_drift_hz, std::span<std::uint32_t> flags = {},
                       std::span<double> drift_sigma_hz = {});

  // Runs `shadow` beside the primary from the next batch on, handing its
  // comparison to `recorder` every flush_samples samples and at
  // FlushShadow() / destruction.
  // REQUIRES: no shadow yet, no batch processed; recorder outlives this.
  void AttachShadow(ShadowModel shadow, ShadowRecorder* recorder, std::int64_t flush_samples);
  // The shadow, or nullptr.
  const ShadowRunner* shadow() const { return shadow_.get(); }
  // Hands the shadow's comparison so far to the recorder (no-op without a
  // shadow).
  void FlushShadow() {
    if (shadow_ != nullptr) shadow_->Flush();
  }

  const std::string& serial() const { return serial_; }
  std::int64_t version() const { return version_; }
  // "alias production", "version 3" or "latest".
  const std::string& resolved_from() const { return resolved_from_; }
  const Model& model() const { return live_.model(); }
  std::int64_t samples_processed() const { return cursor_.total_samples(); }
  // The drift alarm events of the batches processed since the last call,
  // oldest first.
  std::vector<DriftAlarmEvent> TakeAlarmEvents();
  bool alarmed() const { return monitor_.alarmed(); }

 private:
  std::string serial_;
  std::int64_t version_;
  std::string resolved_from_;
  LiveCompensator live_;
  StreamCursor cursor_;
  DriftMonitor monitor_;
  std::vector<DriftAlarmEvent> alarm_events_;  // all of them; reserved so a batch rarely allocates
  std::unique_ptr<ShadowRunner> shadow_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_COMPENSATION_SESSION_H_
