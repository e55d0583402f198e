#include "server/engine/shadow_recorder.h"

#include <chrono>
#include <utility>

#include "absl/time/clock.h"

namespace gyrocomp {
namespace {

void Merge(const ShadowComparison& delta, ShadowComparison* into) { into->sums.Add(delta.sums); }

}  // namespace

ShadowRecorder::ShadowRecorder(ModelRegistry* registry, absl::Duration interval)
    : registry_(registry), interval_(interval), writer_([this] { Run(); }) {}

ShadowRecorder::~ShadowRecorder() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  wake_.notify_all();
  writer_.join();
}

void ShadowRecorder::Add(const ShadowComparison& delta) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    Key key{delta.serial, delta.primary_version, delta.shadow_version};
    auto [it, inserted] = pending_.try_emplace(std::move(key), delta);
    if (!inserted) Merge(delta, &it->second);
    ++added_;
  }
}

absl::Status ShadowRecorder::Flush() {
  std::unique_lock<std::mutex> lock(mu_);
  const std::uint64_t target = added_;
  if (written_ >= target) return absl::OkStatus();
  if (target > wanted_) wanted_ = target;
  wake_.notify_all();
  done_.wait(lock, [&] { return written_ >= target; });
  return last_round_;
}

absl::StatusOr<std::vector<ShadowComparison>> ShadowRecorder::List(const std::string& serial) {
  if (absl::Status s = Flush(); !s.ok()) return s;
  return registry_->ListShadowComparisons(serial);
}

absl::Status ShadowRecorder::Write(std::map<Key, ShadowComparison>& batch) {
  absl::Status first;
  for (auto& [key, delta] : batch) {
    absl::Status s = registry_->AddShadowComparison(delta);
    if (s.ok()) continue;
    if (first.ok()) first = s;
    std::lock_guard<std::mutex> lock(mu_);
    auto [it, inserted] = pending_.try_emplace(key, delta);
    if (!inserted) Merge(delta, &it->second);
  }
  return first;
}

void ShadowRecorder::Run() {
  std::unique_lock<std::mutex> lock(mu_);
  const auto interval = absl::ToChronoMilliseconds(interval_);
  for (;;) {
    wake_.wait_for(lock, interval, [&] { return stop_ || wanted_ > written_; });
    const bool stopping = stop_;
    std::map<Key, ShadowComparison> batch;
    batch.swap(pending_);
    const std::uint64_t covered = added_;
    lock.unlock();
    absl::Status round = batch.empty() ? absl::OkStatus() : Write(batch);
    lock.lock();
    written_ = covered;
    last_round_ = std::move(round);
    done_.notify_all();
    if (stopping) return;
  }
}

}  // namespace gyrocomp
