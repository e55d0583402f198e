#ifndef GYROCOMP_SERVER_ENGINE_SHADOW_RUNNER_H_
#define GYROCOMP_SERVER_ENGINE_SHADOW_RUNNER_H_

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "core/live/live_compensator.h"
#include "core/metrics/series_comparison.h"
#include "core/model/model.h"
#include "registry/model_registry.h"
#include "server/engine/sample_batch.h"
#include "server/engine/shadow_recorder.h"

namespace gyrocomp {

// A shadow version chosen when a Compensate stream opened.
struct ShadowModel {
  std::int64_t version = 0;
  std::string resolved_from;  // "alias candidate", "version 3", "latest"
  std::shared_ptr<const Model> model;
};

// The shadow side of one Compensate stream: the shadow model's own live
// path (LiveCompensator, same options as the primary's) over the same
// checked batches, and the comparison of its compensated series with the
// primary's (ComparisonAccumulator). Every `flush_samples` samples, and at
// Flush(), the comparison's delta goes to the ShadowRecorder (a short lock;
// the registry is written by the recorder's thread). The primary's answers
// are only read, never changed.
//
// Step() does not allocate: one model evaluation per sample on fixed
// chunk buffers, plus the accumulators' O(1) sums. Not thread-safe: one
// per stream.
class ShadowRunner {
 public:
  // REQUIRES: shadow.model != nullptr; recorder outlives this;
  // flush_samples >= 1.
  ShadowRunner(std::string serial, std::int64_t primary_version, ShadowModel shadow,
               const LiveOptions& options, ShadowRecorder* recorder, std::int64_t flush_samples);
  // Flush().
  ~ShadowRunner();
  ShadowRunner(const ShadowRunner&) = delete;
  ShadowRunner& operator=(const ShadowRunner&) = delete;

  // The batch the primary just answered (already checked by the stream's
  // cursor), with the primary's compensated bias and flags.
  // REQUIRES: equal sizes; starts_record as the cursor's step said.
  void Step(const SampleBatchView& batch, bool starts_record,
            std::span<const double> primary_compensated_hz,
            std::span<const std::uint32_t> primary_flags);

  // Hands the sums not yet handed over to the recorder.
  void Flush();

  std::int64_t version() const { return shadow_.version; }
  const std::string& resolved_from() const { return shadow_.resolved_from; }

 private:
  static constexpr std::size_t kChunk = 256;

  std::string serial_;
  std::int64_t primary_version_;
  ShadowModel shadow_;
  LiveCompensator live_;
  ComparisonAccumulator comparison_;
  ShadowRecorder* recorder_;
  std::int64_t flush_samples_;
  std::array<double, kChunk> compensated_{};
  std::array<double, kChunk> drift_{};
  std::array<std::uint32_t, kChunk> flags_{};
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_SHADOW_RUNNER_H_
