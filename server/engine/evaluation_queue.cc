#include "server/engine/evaluation_queue.h"

#include <utility>

#include "absl/strings/str_cat.h"

namespace gyrocomp {

EvaluationQueue::EvaluationQueue(int threads, std::size_t queue)
    : queue_(queue), pool_(std::make_unique<WorkerPool>(threads, queue)) {}

EvaluationQueue::~EvaluationQueue() {
  Shutdown();
  pool_.reset();  // joins the workers
}

void EvaluationQueue::Shutdown() { pool_->Shutdown(); }

absl::Status EvaluationQueue::Run(std::function<void()> work) {
  absl::Status s = pool_->Submit(std::move(work));
  if (absl::IsResourceExhausted(s)) {
    return absl::ResourceExhaustedError(absl::StrCat(
        "evaluation ", s.message(), ": evaluation queue = ", queue_, "; try again later"));
  }
  return s;
}

}  // namespace gyrocomp
