#ifndef GYROCOMP_SERVER_ENGINE_ENGINE_H_
#define GYROCOMP_SERVER_ENGINE_ENGINE_H_

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/data/record.h"
#include "core/live/evaluate.h"
#include "core/model/export_file.h"
#include "core/model/model.h"
#include "registry/model_registry.h"
#include "server/engine/alarm_hub.h"
#include "server/engine/compensation_session.h"
#include "server/engine/evaluation_queue.h"
#include "server/engine/model_store.h"
#include "server/engine/model_transfer.h"
#include "server/engine/shadow_recorder.h"
#include "server/engine/stream_limits.h"
#include "server/engine/training_job.h"
#include "server/engine/training_queue.h"
#include "server/engine/training_stats.h"
#include "server/engine/version_selection.h"

namespace gyrocomp {

struct EngineOptions {
  // Decoded models kept in memory (LRU by serial and version).
  std::size_t model_cache_capacity = 64;
  // Selector resolutions kept while the registry's change feed is live
  // (server/engine/resolution_cache.h).
  std::size_t resolution_cache_capacity = 4096;
  // Threads that train; trainings beyond these wait in the queue.
  int training_threads = 2;
  // Trainings allowed to wait; one more is RESOURCE_EXHAUSTED.
  std::size_t training_queue = 16;
  // Threads that score Evaluate calls, and how many may wait.
  int evaluation_threads = 2;
  std::size_t evaluation_queue = 64;
  // Per-call data limits.
  StreamLimits limits;
  // Longest notes and station id accepted, bytes.
  std::size_t max_notes_bytes = 4096;
  std::size_t max_station_bytes = 64;
  // Shadowed Compensate streams hand their comparison to the recorder every
  // this many samples (and at stream end); the recorder writes the merged
  // sums to the registry every shadow_write_interval.
  std::int64_t shadow_flush_samples = 4096;
  absl::Duration shadow_write_interval = absl::Seconds(2);
};

// The server's gRPC-free parts, built and torn down in the right order:
// the model store (registry and caches), the training queue and the
// evaluation queue. It also opens Compensate streams' sessions. Service
// classes validate and convert messages, then call the part that does the
// work (models(), training(), evaluations()).
//
// Thread-safe.
class Engine {
 public:
  // REQUIRES: registry != nullptr.
  Engine(std::unique_ptr<ModelRegistry> registry, const EngineOptions& options);
  // Cancels running trainings, waits for the workers, closes the registry.
  ~Engine();

  const EngineOptions& options() const { return options_; }
  ModelStore& models() { return models_; }
  TrainingQueue& training() { return training_; }
  EvaluationQueue& evaluations() { return evaluations_; }
  // Drift alarms of the Compensate streams (alarm_hub.h).
  AlarmHub& alarms() { return alarms_; }
  ShadowRecorder& shadows() { return shadows_; }

  // A Compensate stream's session over the selected model with
  // options().limits; allow_period_mismatch as the header's
  // (CompensationSession). Errors as ModelStore::LoadModel. With `shadow`,
  // the session also runs that version (CompensationSession::AttachShadow,
  // recording into shadows()): NOT_FOUND (naming the shadow) when it does
  // not resolve, INVALID_ARGUMENT when it is the primary version,
  // FAILED_PRECONDITION when its sample period differs from the primary's.
  absl::StatusOr<std::unique_ptr<CompensationSession>> OpenCompensation(
      const std::string& serial, const VersionSelection& selection,
      bool allow_period_mismatch = false,
      const std::optional<VersionSelection>& shadow = std::nullopt);

  // Stops taking trainings and evaluations and cancels the running and
  // queued trainings.
  void Shutdown();

 private:
  EngineOptions options_;
  // Destroyed in reverse: the queues join their workers while the store
  // (which running trainings write to) still exists.
  ModelStore models_;
  ShadowRecorder shadows_;  // writes to models_' registry
  TrainingQueue training_;
  EvaluationQueue evaluations_;
  AlarmHub alarms_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_ENGINE_H_
