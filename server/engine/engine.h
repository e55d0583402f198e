#ifndef GYROCOMP_SERVER_ENGINE_ENGINE_H_
#define GYROCOMP_SERVER_ENGINE_ENGINE_H_

#include <cstddef>
#include <cstdint>
#include <functional>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/data/record.h"
#include "core/model/evaluate.h"
#include "core/model/model.h"
#include "registry/model_registry.h"
#include "server/engine/compensation_session.h"
#include "server/engine/model_cache.h"
#include "server/engine/resolution_cache.h"
#include "server/engine/stream_limits.h"
#include "server/engine/training_job.h"
#include "server/engine/training_stats.h"
#include "server/engine/version_selection.h"
#include "server/engine/worker_pool.h"
#include "server/export/export_file.h"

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
};

// A model chosen by a selector.
struct ResolvedModel {
  std::int64_t version = 0;
  std::string resolved_from;  // "alias production", "version 3", "latest"
  std::shared_ptr<const Model> model;
};

// Everything the server does, without gRPC: opens compensation sessions,
// runs trainings on a bounded worker pool, evaluates, and fronts the
// registry (with the decoded-model cache in between). Service classes
// validate and convert messages, then call this.
//
// Thread-safe.
class Engine {
 public:
  // REQUIRES: registry != nullptr. Subscribes to the registry's change
  // feed when it has one (PostgreSQL), which keeps the caches coherent with
  // the writes of other replicas.
  Engine(std::unique_ptr<ModelRegistry> registry, const EngineOptions& options);
  // Cancels running trainings, waits for the workers, closes the registry.
  ~Engine();

  const EngineOptions& options() const { return options_; }
  ModelRegistry& registry() { return *registry_; }

  // Resolves a selector and loads the model through the cache.
  // INVALID_ARGUMENT for a malformed serial or alias, NOT_FOUND for an
  // unknown serial, version or alias.
  absl::StatusOr<ResolvedModel> LoadModel(const std::string& serial,
                                          const VersionSelection& selection);

  // The version a selector picks; *resolved_from says how ("alias
  // production", "version 3", "latest"). Errors as LoadModel.
  absl::StatusOr<std::int64_t> ResolveVersion(const std::string& serial,
                                              const VersionSelection& selection,
                                              std::string* resolved_from);

  // A version as stored (info and encoded bytes), through the model cache
  // that Compensate streams use: a cached version reads nothing from the
  // registry. NOT_FOUND for an unknown serial or version.
  absl::StatusOr<std::shared_ptr<const StoredModel>> StoredVersion(const std::string& serial,
                                                                   std::int64_t version) {
    return cache_.GetStored(serial, version);
  }

  absl::StatusOr<std::unique_ptr<CompensationSession>> OpenCompensation(
      const std::string& serial, const VersionSelection& selection);

  // Checks the spec (serial, alias, notes and station sizes, recipe and
  // its options, parent version), then queues a job on the worker pool.
  // INVALID_ARGUMENT / NOT_FOUND for a bad spec, RESOURCE_EXHAUSTED when
  // the queue is full, UNAVAILABLE while shutting down.
  absl::StatusOr<std::shared_ptr<TrainingJob>> StartTraining(TrainingSpec spec,
                                                             std::vector<Record> records);

  // Checks only the spec (the part of StartTraining that needs no data), so
  // a stream can be refused before its samples are sent.
  absl::Status CheckTrainingSpec(const TrainingSpec& spec);

  absl::StatusOr<Evaluation> Evaluate(const std::string& serial, const VersionSelection& selection,
                                      const std::vector<Record>& records);

  // Runs `work` (an evaluation) on the evaluation pool, off the RPC
  // threads. RESOURCE_EXHAUSTED when its queue is full, UNAVAILABLE while
  // shutting down.
  absl::Status RunEvaluation(std::function<void()> work);

  // The gyro's scale factor from the registry, Hz of beat frequency per
  // deg/h; 0 when it has none. NOT_FOUND for an unknown serial.
  absl::StatusOr<double> ScaleFactorHzPerDegPerHour(const std::string& serial);

  // The selected version as an export file, with the gyro's scale factor.
  absl::StatusOr<ExportedModel> Export(const std::string& serial,
                                       const VersionSelection& selection);

  // Stores an export file as the next version of `serial` (and the file's
  // scale factor, when it has one, as the gyro's). DATA_LOSS for a
  // corrupt file (checksum, framing, or a model that does not decode);
  // INVALID_ARGUMENT when the file's serial (or its model's) differs from
  // `serial`; FAILED_PRECONDITION for an unknown format version.
  struct Imported {
    ModelVersionInfo info;
    std::int64_t source_version = 0;
  };
  absl::StatusOr<Imported> Import(const std::string& serial, std::string_view file,
                                  const std::string& set_alias, const std::string& actor);

  // Deletes a version (FAILED_PRECONDITION while aliased) and drops it from
  // the cache.
  absl::Status DeleteVersion(const std::string& serial, std::int64_t version);

  // Stops taking trainings and cancels the running and queued ones.
  void Shutdown();

  ModelCache::Stats cache_stats() const { return cache_.stats(); }
  // True while resolutions are cached, i.e. the registry's change feed is
  // live (never with SQLite).
  bool resolution_cache_live() const { return resolutions_.live(); }

  // Trainings waiting in the queue and running now, and what finished ones
  // did (durations, outcomes).
  std::size_t trainings_queued() const { return pool_->queued(); }
  std::size_t trainings_running() const { return pool_->running(); }
  const TrainingStats& training_stats() const { return training_stats_; }

 private:
  EngineOptions options_;
  std::unique_ptr<ModelRegistry> registry_;
  ModelCache cache_;
  ResolutionCache resolutions_;
  std::mutex jobs_mu_;
  std::list<std::weak_ptr<TrainingJob>> jobs_;  // for cancellation on shutdown
  TrainingStats training_stats_;
  // Declared last: destroyed first, so its threads are joined while the
  // registry and cache still exist.
  std::unique_ptr<WorkerPool> pool_;
  std::unique_ptr<WorkerPool> evaluation_pool_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_ENGINE_H_
