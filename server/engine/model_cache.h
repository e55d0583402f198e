#ifndef GYROCOMP_SERVER_ENGINE_MODEL_CACHE_H_
#define GYROCOMP_SERVER_ENGINE_MODEL_CACHE_H_

#include <cstdint>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

#include "absl/status/statusor.h"
#include "core/model/model.h"
#include "registry/model_registry.h"

namespace gyrocomp {

// Decoded models kept in memory with their stored versions (info and
// encoded bytes), a bounded LRU keyed by (serial, version). Versions are
// immutable, so an entry never goes stale; a deleted version is dropped with
// Erase(). A miss reads the registry and decodes the model (outside the
// lock, so one slow load does not block hits); the streams themselves hold
// shared_ptrs and never touch the registry per sample. Compensate streams
// (Get) and GetModel (GetStored) share the entries.
//
// Thread-safe.
class ModelCache {
 public:
  // REQUIRES: registry outlives the cache; capacity >= 1.
  ModelCache(ModelRegistry* registry, std::size_t capacity);

  // The decoded model. NOT_FOUND for an unknown serial or version,
  // DATA_LOSS / FAILED_PRECONDITION when the stored bytes do not decode,
  // INTERNAL when they decode to a model of another serial.
  absl::StatusOr<std::shared_ptr<const Model>> Get(const std::string& serial, std::int64_t version);

  // The stored version (info and encoded bytes) as GetModel returns it.
  // A miss reads the registry and caches the decoded model as Get() does;
  // bytes that do not decode (or decode to another serial) are returned
  // anyway, uncached: GetModel hands out what is stored. NOT_FOUND for an
  // unknown serial or version.
  absl::StatusOr<std::shared_ptr<const StoredModel>> GetStored(const std::string& serial,
                                                               std::int64_t version);

  void Erase(const std::string& serial, std::int64_t version);

  struct Stats {
    std::int64_t hits = 0;
    std::int64_t misses = 0;
    std::size_t size = 0;
  };
  Stats stats() const;

 private:
  using Key = std::pair<std::string, std::int64_t>;
  struct Entry {
    std::shared_ptr<const Model> model;
    std::shared_ptr<const StoredModel> stored;
    std::list<Key>::iterator lru_pos;
  };

  // The entry of `key`, counted as a hit, or nullopt (counted as a miss).
  std::optional<Entry> Find(const Key& key);
  // Reads the version from the registry and decodes it; `stored` is set
  // whenever the registry read succeeded, also when decoding fails.
  absl::StatusOr<std::shared_ptr<const Model>> Load(const Key& key,
                                                    std::shared_ptr<const StoredModel>* stored);
  // Adds a loaded entry, or returns the one another thread added meanwhile
  // (so all streams share one model).
  Entry Insert(const Key& key, std::shared_ptr<const Model> model,
               std::shared_ptr<const StoredModel> stored);

  ModelRegistry* registry_;
  std::size_t capacity_;
  mutable std::mutex mu_;
  std::list<Key> lru_;  // front = most recently used
  std::map<Key, Entry> entries_;
  std::int64_t hits_ = 0;
  std::int64_t misses_ = 0;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_MODEL_CACHE_H_
