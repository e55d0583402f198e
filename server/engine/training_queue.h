#ifndef GYROCOMP_SERVER_ENGINE_TRAINING_QUEUE_H_
#define GYROCOMP_SERVER_ENGINE_TRAINING_QUEUE_H_

#include <cstddef>
#include <list>
#include <memory>
#include <mutex>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/data/record.h"
#include "core/train/recipe.h"
#include "server/engine/model_store.h"
#include "server/engine/training_job.h"
#include "server/engine/training_stats.h"
#include "server/engine/worker_pool.h"

namespace gyrocomp {

struct TrainingQueueOptions {
  // Threads that train; trainings beyond these wait in the queue.
  int threads = 2;
  // Trainings allowed to wait; one more is RESOURCE_EXHAUSTED.
  std::size_t queue = 16;
  // Longest notes and station id accepted, bytes.
  std::size_t max_notes_bytes = 4096;
  std::size_t max_station_bytes = 64;
};

// Training admission: checks a TrainingSpec, builds its recipe, and runs
// the training on a bounded worker pool, never on an RPC thread. Keeps the
// running jobs so Shutdown() can cancel them, and the finished ones'
// outcomes (TrainingStats).
//
// Thread-safe.
class TrainingQueue {
 public:
  // REQUIRES: store outlives the queue.
  TrainingQueue(ModelStore* store, const TrainingQueueOptions& options);
  // Shuts down and joins the workers.
  ~TrainingQueue();

  // Checks the spec (serial, alias, notes and station sizes, recipe and
  // its options, parent version): the part of Start that needs no data, so
  // a stream can be refused before its samples are sent. INVALID_ARGUMENT /
  // NOT_FOUND naming the field.
  absl::Status CheckSpec(const TrainingSpec& spec);

  // CheckSpec, then queues a job. RESOURCE_EXHAUSTED when the queue is
  // full, UNAVAILABLE while shutting down.
  absl::StatusOr<std::shared_ptr<TrainingJob>> Start(TrainingSpec spec,
                                                     std::vector<Record> records);

  // Stops taking trainings and cancels the running and queued ones.
  void Shutdown();

  // Trainings waiting in the queue and running now, and what finished ones
  // did (durations, outcomes).
  std::size_t queued() const { return pool_->queued(); }
  std::size_t running() const { return pool_->running(); }
  const TrainingStats& stats() const { return stats_; }

 private:
  // The spec's recipe, once the spec passes CheckSpec's checks.
  absl::StatusOr<Recipe> Admit(const TrainingSpec& spec);

  ModelStore* store_;
  TrainingQueueOptions options_;
  std::mutex jobs_mu_;
  std::list<std::weak_ptr<TrainingJob>> jobs_;  // for cancellation on shutdown
  TrainingStats stats_;
  // Declared last: destroyed first, so its threads are joined while the
  // stats and the store still exist.
  std::unique_ptr<WorkerPool> pool_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_TRAINING_QUEUE_H_
