#include "server/engine/model_cache.h"

#include "absl/strings/str_cat.h"
#include "core/model/model_codec.h"

namespace gyrocomp {

ModelCache::ModelCache(ModelRegistry* registry, std::size_t capacity)
    : registry_(registry), capacity_(capacity < 1 ? 1 : capacity) {}

absl::StatusOr<std::shared_ptr<const Model>> ModelCache::Get(const std::string& serial,
                                                             std::int64_t version) {
  const Key key(serial, version);
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = entries_.find(key);
    if (it != entries_.end()) {
      ++hits_;
      lru_.splice(lru_.begin(), lru_, it->second.lru_pos);
      return it->second.model;
    }
    ++misses_;
  }

  absl::StatusOr<StoredModel> stored = registry_->GetVersion(serial, version, true);
  if (!stored.ok()) return stored.status();
  absl::StatusOr<Model> decoded = DecodeModel(stored->model_bytes);
  if (!decoded.ok()) {
    return absl::Status(decoded.status().code(),
                        absl::StrCat("stored model ", serial, " version ", version,
                                     " does not decode: ", decoded.status().message()));
  }
  if (decoded->serial != serial) {
    return absl::InternalError(absl::StrCat("stored model ", serial, " version ", version,
                                            " belongs to serial ", decoded->serial));
  }
  auto model = std::make_shared<const Model>(*std::move(decoded));

  std::lock_guard<std::mutex> lock(mu_);
  auto it = entries_.find(key);
  if (it != entries_.end()) {
    // Another thread loaded it meanwhile; keep theirs so all streams share one.
    lru_.splice(lru_.begin(), lru_, it->second.lru_pos);
    return it->second.model;
  }
  lru_.push_front(key);
  entries_.emplace(key, Entry{model, lru_.begin()});
  while (entries_.size() > capacity_) {
    entries_.erase(lru_.back());
    lru_.pop_back();
  }
  return model;
}

void ModelCache::Erase(const std::string& serial, std::int64_t version) {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = entries_.find(Key(serial, version));
  if (it == entries_.end()) return;
  lru_.erase(it->second.lru_pos);
  entries_.erase(it);
}

ModelCache::Stats ModelCache::stats() const {
  std::lock_guard<std::mutex> lock(mu_);
  return {hits_, misses_, entries_.size()};
}

}  // namespace gyrocomp
