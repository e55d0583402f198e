#include "server/engine/shadow_runner.h"

#include <algorithm>
#include <utility>

namespace gyrocomp {

ShadowRunner::ShadowRunner(std::string serial, std::int64_t primary_version, ShadowModel shadow,
                           const LiveOptions& options, ShadowRecorder* recorder,
                           std::int64_t flush_samples)
    : serial_(std::move(serial)),
      primary_version_(primary_version),
      shadow_(std::move(shadow)),
      live_(shadow_.model, options),
      recorder_(recorder),
      flush_samples_(flush_samples) {}

ShadowRunner::~ShadowRunner() { Flush(); }

void ShadowRunner::Step(const SampleBatchView& batch, bool starts_record,
                        std::span<const double> primary_compensated_hz,
                        std::span<const std::uint32_t> primary_flags) {
  if (starts_record) {
    live_.StartRecord();
    comparison_.StartRecord();
  }
  // LiveCompensator's outputs are the same for any split of a record.
  for (std::size_t at = 0; at < batch.t_s.size(); at += kChunk) {
    const std::size_t n = std::min(kChunk, batch.t_s.size() - at);
    live_.StepBatch(batch.t_s.subspan(at, n), batch.bias_hz.subspan(at, n),
                    batch.intensity_v.subspan(at, n), {compensated_.data(), n}, {drift_.data(), n},
                    {flags_.data(), n});
    comparison_.Add(primary_compensated_hz.subspan(at, n), {compensated_.data(), n},
                    primary_flags.subspan(at, n), {flags_.data(), n});
  }
  if (comparison_.pending_samples() >= flush_samples_) Flush();
}

void ShadowRunner::Flush() {
  if (comparison_.pending_samples() == 0) return;
  ShadowComparison delta;
  delta.serial = serial_;
  delta.primary_version = primary_version_;
  delta.shadow_version = shadow_.version;
  delta.sample_period_s = shadow_.model->sample_period_s;
  delta.sums = comparison_.TakeSums();
  recorder_->Add(delta);
}

}  // namespace gyrocomp
