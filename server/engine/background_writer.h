#ifndef GYROCOMP_SERVER_ENGINE_BACKGROUND_WRITER_H_
#define GYROCOMP_SERVER_ENGINE_BACKGROUND_WRITER_H_

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>

#include "absl/status/status.h"
#include "absl/time/time.h"

namespace gyrocomp {

// One thread that writes queued work to the registry off the threads that
// queue it (Compensate reactors): it runs `round` every `interval`, when
// Flush() asks, and once more when destroyed. The owner keeps the queue:
// it adds an item under its own lock and then calls Queued(); `round`
// takes the queue under that lock, writes it, re-queues what should be
// retried, and returns the first error.
//
// Flush() waits until every item queued (Queued() returned) before the
// call has been offered to the registry by a finished round.
//
// Thread-safe. `round` runs on the writer thread only, never concurrently
// with itself, also when nothing is queued (then it should return at once).
class BackgroundWriter {
 public:
  // REQUIRES: interval > 0; `round` outlives the writer (the owner declares
  // this member after the queue `round` reads).
  BackgroundWriter(absl::Duration interval, std::function<absl::Status()> round);
  // Runs a last round for what is queued, then stops the thread.
  ~BackgroundWriter();
  BackgroundWriter(const BackgroundWriter&) = delete;
  BackgroundWriter& operator=(const BackgroundWriter&) = delete;

  // Counts one queued item; does not wait. With write_now the writer starts
  // a round at once instead of at its next interval.
  void Queued(bool write_now = false);
  // Waits as above. Returns the error of the round that ended the wait
  // (their retry, if any, is the next round's), and OK without waiting
  // when finished rounds had covered every item already: an error of such
  // an earlier round is not reported again.
  absl::Status Flush();

 private:
  void Run();

  const absl::Duration interval_;
  const std::function<absl::Status()> round_;
  std::mutex mu_;
  std::condition_variable wake_;  // the writer: a flush, a stop
  std::condition_variable done_;  // Flush(): a round finished
  std::uint64_t queued_ = 0;      // Queued() calls so far
  std::uint64_t written_ = 0;     // Queued() calls covered by finished rounds
  std::uint64_t wanted_ = 0;      // the highest `queued_` a Flush() waits for
  absl::Status last_round_;
  bool stop_ = false;
  std::thread thread_;  // last: starts after the rest is built
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_BACKGROUND_WRITER_H_
