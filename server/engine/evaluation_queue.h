#ifndef GYROCOMP_SERVER_ENGINE_EVALUATION_QUEUE_H_
#define GYROCOMP_SERVER_ENGINE_EVALUATION_QUEUE_H_

#include <cstddef>
#include <functional>
#include <memory>

#include "absl/status/status.h"
#include "server/engine/worker_pool.h"

namespace gyrocomp {

// Where Evaluate calls are scored: a bounded worker pool of its own, so
// that long evaluations neither hold RPC threads nor wait behind trainings.
//
// Thread-safe.
class EvaluationQueue {
 public:
  // REQUIRES: threads >= 1.
  EvaluationQueue(int threads, std::size_t queue);
  // Shuts down and joins the workers (queued work is dropped).
  ~EvaluationQueue();

  // Runs `work` (an evaluation) on the pool. RESOURCE_EXHAUSTED naming the
  // queue length when it is full, UNAVAILABLE while shutting down.
  absl::Status Run(std::function<void()> work);

  // Stops taking work.
  void Shutdown();

 private:
  std::size_t queue_;
  std::unique_ptr<WorkerPool> pool_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_EVALUATION_QUEUE_H_
