#include "server/engine/shadow_recorder.h"

#include <utility>

namespace gyrocomp {
namespace {

void Merge(const ShadowComparison& delta, ShadowComparison* into) { into->sums.Add(delta.sums); }

}  // namespace

ShadowRecorder::ShadowRecorder(ModelRegistry* registry, absl::Duration interval)
    : registry_(registry), writer_(interval, [this] { return Round(); }) {}

void ShadowRecorder::Add(const ShadowComparison& delta) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    Key key{delta.serial, delta.primary_version, delta.shadow_version};
    auto [it, inserted] = pending_.try_emplace(std::move(key), delta);
    if (!inserted) Merge(delta, &it->second);
  }
  writer_.Queued();
}

absl::Status ShadowRecorder::Flush() { return writer_.Flush(); }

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

absl::Status ShadowRecorder::Round() {
  std::map<Key, ShadowComparison> batch;
  {
    std::lock_guard<std::mutex> lock(mu_);
    batch.swap(pending_);
  }
  return batch.empty() ? absl::OkStatus() : Write(batch);
}

}  // namespace gyrocomp
