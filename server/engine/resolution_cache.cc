#include "server/engine/resolution_cache.h"

namespace gyrocomp {

ResolutionCache::ResolutionCache(ModelCache* models, std::size_t capacity)
    : models_(models), capacity_(capacity < 1 ? 1 : capacity) {}

ResolutionCache::Lookup ResolutionCache::Find(const std::string& serial,
                                              const std::string& selector) {
  std::lock_guard<std::mutex> lock(mu_);
  Lookup lookup;
  lookup.generation = generation_;
  if (!live_) return lookup;
  auto it = entries_.find(Key(serial, selector));
  if (it != entries_.end()) lookup.version = it->second;
  return lookup;
}

void ResolutionCache::Insert(const std::string& serial, const std::string& selector,
                             std::int64_t version, std::uint64_t generation) {
  std::lock_guard<std::mutex> lock(mu_);
  if (!live_ || generation != generation_) return;
  if (entries_.size() >= capacity_) entries_.clear();
  entries_[Key(serial, selector)] = version;
}

void ResolutionCache::OnChange(const RegistryChange& change) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    ++generation_;
    // The serial's entries sort together: [serial, "") .. next serial.
    auto it = entries_.lower_bound(Key(change.serial, std::string()));
    while (it != entries_.end() && it->first.first == change.serial) {
      it = entries_.erase(it);
    }
  }
  if (change.kind == RegistryChange::Kind::kVersionDeleted) {
    models_->Erase(change.serial, change.version);
  }
}

void ResolutionCache::OnFeedState(bool live) {
  std::lock_guard<std::mutex> lock(mu_);
  ++generation_;
  live_ = live;
  // Changes may have been missed around a state change.
  entries_.clear();
}

bool ResolutionCache::live() const {
  std::lock_guard<std::mutex> lock(mu_);
  return live_;
}

}  // namespace gyrocomp
