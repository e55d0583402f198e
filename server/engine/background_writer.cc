#include "server/engine/background_writer.h"

#include <utility>

namespace gyrocomp {

BackgroundWriter::BackgroundWriter(absl::Duration interval, std::function<absl::Status()> round)
    : interval_(interval), round_(std::move(round)), thread_([this] { Run(); }) {}

BackgroundWriter::~BackgroundWriter() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void BackgroundWriter::Queued(bool write_now) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    ++queued_;
    if (!write_now) return;
    wanted_ = queued_;
  }
  wake_.notify_all();
}

absl::Status BackgroundWriter::Flush() {
  std::unique_lock<std::mutex> lock(mu_);
  const std::uint64_t target = queued_;
  if (written_ >= target) return absl::OkStatus();
  if (target > wanted_) wanted_ = target;
  wake_.notify_all();
  done_.wait(lock, [&] { return written_ >= target; });
  return last_round_;
}

void BackgroundWriter::Run() {
  std::unique_lock<std::mutex> lock(mu_);
  const auto interval = absl::ToChronoMilliseconds(interval_);
  for (;;) {
    wake_.wait_for(lock, interval, [&] { return stop_ || wanted_ > written_; });
    const bool stopping = stop_;
    // Taken before the round reads the queue: every item counted here was
    // queued before Queued() counted it, so the round sees it.
    const std::uint64_t covered = queued_;
    lock.unlock();
    absl::Status round = round_();
    lock.lock();
    written_ = covered;
    last_round_ = std::move(round);
    done_.notify_all();
    if (stopping) return;
  }
}

}  // namespace gyrocomp
