#include "server/engine/compensation_session.h"

#include <utility>

#include "absl/strings/str_cat.h"

namespace gyrocomp {
namespace {

LiveOptions StreamOptions(bool allow_period_mismatch) {
  LiveOptions o;
  o.bridge_gaps = !allow_period_mismatch;
  return o;
}

PeriodCheck ModelPeriod(const std::string& serial, std::int64_t version, const Model& model,
                        bool allow_period_mismatch) {
  PeriodCheck p;
  p.model_period_s = model.sample_period_s;
  p.allow_mismatch = allow_period_mismatch;
  p.model_label = absl::StrCat("model ", serial, " version ", version);
  return p;
}

}  // namespace

CompensationSession::CompensationSession(std::string serial, std::int64_t version,
                                         std::string resolved_from,
                                         std::shared_ptr<const Model> model,
                                         const StreamLimits& limits, bool allow_period_mismatch)
    : serial_(std::move(serial)),
      version_(version),
      resolved_from_(std::move(resolved_from)),
      live_(model, StreamOptions(allow_period_mismatch)),
      cursor_(limits, /*limit_total_samples=*/false,
              ModelPeriod(serial_, version_, *model, allow_period_mismatch)),
      monitor_(model->sample_period_s) {
  alarm_events_.reserve(4);  // the monitor's hysteresis: rarely more than one a batch
}

absl::Status CompensationSession::Process(const SampleBatchView& batch,
                                          std::span<double> compensated_bias_hz,
                                          std::span<double> predicted_drift_hz,
                                          std::span<std::uint32_t> flags,
                                          std::span<double> drift_sigma_hz) {
  StreamCursor::Step step;
  if (absl::Status s = cursor_.Accept(batch, &step); !s.ok()) return s;
  if (step.starts_record) live_.StartRecord();
  live_.StepBatch(batch.t_s, batch.bias_hz, batch.intensity_v, compensated_bias_hz,
                  predicted_drift_hz, flags, drift_sigma_hz);
  if (step.starts_record) monitor_.StartRecord();
  for (std::size_t i = 0; i < batch.t_s.size(); ++i) {
    const auto event = monitor_.Add(batch.t_s[i], compensated_bias_hz[i], predicted_drift_hz[i],
                                    flags.empty() ? 0u : flags[i]);
    if (event) alarm_events_.push_back(*event);
  }
  if (shadow_ != nullptr) shadow_->Step(batch, step.starts_record, compensated_bias_hz, flags);
  return absl::OkStatus();
}

std::vector<DriftAlarmEvent> CompensationSession::TakeAlarmEvents() {
  std::vector<DriftAlarmEvent> out(alarm_events_.begin(), alarm_events_.end());
  alarm_events_.clear();
  return out;
}

void CompensationSession::AttachShadow(ShadowModel shadow, ShadowRecorder* recorder,
                                       std::int64_t flush_samples) {
  shadow_ = std::make_unique<ShadowRunner>(serial_, version_, std::move(shadow), live_.options(),
                                           recorder, flush_samples);
}

}  // namespace gyrocomp
