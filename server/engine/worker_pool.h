#ifndef GYROCOMP_SERVER_ENGINE_WORKER_POOL_H_
#define GYROCOMP_SERVER_ENGINE_WORKER_POOL_H_

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "absl/status/status.h"

namespace gyrocomp {

// A fixed set of threads running queued tasks in FIFO order, with a bounded
// queue so a burst of training requests is refused rather than piled up.
//
// Thread-safe. The destructor stops accepting, runs what is already queued
// and joins the threads (tasks are expected to notice cancellation
// themselves).
class WorkerPool {
 public:
  // REQUIRES: num_threads >= 1.
  WorkerPool(int num_threads, std::size_t max_queued);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // Queues `task`. RESOURCE_EXHAUSTED when max_queued tasks are already
  // waiting (running ones do not count); UNAVAILABLE after Shutdown().
  absl::Status Submit(std::function<void()> task);

  // Stops accepting; already queued tasks still run. Idempotent.
  void Shutdown();

  // Tasks waiting and running right now.
  std::size_t queued() const;
  std::size_t running() const;

 private:
  void Loop();

  const std::size_t max_queued_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<std::function<void()>> queue_;
  std::size_t running_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_WORKER_POOL_H_
