#include "server/engine/model_cache.h"

#include "absl/strings/str_cat.h"
#include "core/model/model_codec.h"

namespace gyrocomp {

ModelCache::ModelCache(ModelRegistry* registry, std::size_t capacity)
    : registry_(registry), capacity_(capacity < 1 ? 1 : capacity) {}

std::optional<ModelCache::Entry> ModelCache::Find(const Key& key) {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = entries_.find(key);
  if (it == entries_.end()) {
    ++misses_;
    return std::nullopt;
  }
  ++hits_;
  lru_.splice(lru_.begin(), lru_, it->second.lru_pos);
  return it->second;
}

absl::StatusOr<std::shared_ptr<const Model>> ModelCache::Load(
    const Key& key, std::shared_ptr<const StoredModel>* stored) {
  const auto& [serial, version] = key;
  absl::StatusOr<StoredModel> read = registry_->GetVersion(serial, version, true);
  if (!read.ok()) return read.status();
  *stored = std::make_shared<const StoredModel>(*std::move(read));
  absl::StatusOr<Model> decoded = DecodeModel((*stored)->model_bytes);
  if (!decoded.ok()) {
    return absl::Status(decoded.status().code(),
                        absl::StrCat("stored model ", serial, " version ", version,
                                     " does not decode: ", decoded.status().message()));
  }
  if (decoded->serial != serial) {
    return absl::InternalError(absl::StrCat("stored model ", serial, " version ", version,
                                            " belongs to serial ", decoded->serial));
  }
  return std::make_shared<const Model>(*std::move(decoded));
}

ModelCache::Entry ModelCache::Insert(const Key& key, std::shared_ptr<const Model> model,
                                     std::shared_ptr<const StoredModel> stored) {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = entries_.find(key);
  if (it != entries_.end()) {
    lru_.splice(lru_.begin(), lru_, it->second.lru_pos);
    return it->second;
  }
  lru_.push_front(key);
  const Entry entry{std::move(model), std::move(stored), lru_.begin()};
  entries_.emplace(key, entry);
  while (entries_.size() > capacity_) {
    entries_.erase(lru_.back());
    lru_.pop_back();
  }
  return entry;
}

absl::StatusOr<std::shared_ptr<const Model>> ModelCache::Get(const std::string& serial,
                                                             std::int64_t version) {
  const Key key(serial, version);
  if (std::optional<Entry> hit = Find(key)) return hit->model;
  std::shared_ptr<const StoredModel> stored;
  absl::StatusOr<std::shared_ptr<const Model>> model = Load(key, &stored);
  if (!model.ok()) return model.status();
  return Insert(key, *std::move(model), std::move(stored)).model;
}

absl::StatusOr<std::shared_ptr<const StoredModel>> ModelCache::GetStored(const std::string& serial,
                                                                         std::int64_t version) {
  const Key key(serial, version);
  if (std::optional<Entry> hit = Find(key)) return hit->stored;
  std::shared_ptr<const StoredModel> stored;
  absl::StatusOr<std::shared_ptr<const Model>> model = Load(key, &stored);
  if (stored == nullptr) return model.status();  // the registry read failed
  if (!model.ok()) return stored;                // not runnable: not cached
  return Insert(key, *std::move(model), std::move(stored)).stored;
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
