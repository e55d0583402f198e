#ifndef GYROCOMP_SERVER_ENGINE_RESOLUTION_CACHE_H_
#define GYROCOMP_SERVER_ENGINE_RESOLUTION_CACHE_H_

#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

#include "registry/registry_change.h"
#include "server/engine/model_cache.h"

namespace gyrocomp {

// What selectors ("production", "latest", "7") resolved to, so that opening
// a stream does not ask the registry each time -- kept only while the
// registry's change feed is live, which makes it coherent across replicas:
// every committed put, alias move or delete (by any replica) drops the
// entries of its serial, and a delete also drops the decoded model from the
// ModelCache. While the feed is down (or the backend has none, as SQLite)
// nothing is cached and every lookup reads the registry.
//
// A lookup that raced with a change cannot re-insert a stale answer: Find()
// returns a generation, and Insert() is ignored when any change (or feed
// state change) arrived since.
//
// Thread-safe. The RegistryWatcher callbacks come from the feed's thread.
class ResolutionCache : public RegistryWatcher {
 public:
  // REQUIRES: models outlives the cache; capacity >= 1 (when full, the
  // cache is emptied and starts over).
  ResolutionCache(ModelCache* models, std::size_t capacity);

  struct Lookup {
    std::optional<std::int64_t> version;  // set on a hit
    std::uint64_t generation = 0;         // hand back to Insert()
  };
  Lookup Find(const std::string& serial, const std::string& selector);
  // Remembers a resolution read from the registry after Find() returned
  // `generation`; ignored when the feed is down or anything changed since.
  void Insert(const std::string& serial, const std::string& selector, std::int64_t version,
              std::uint64_t generation);

  void OnChange(const RegistryChange& change) override;
  void OnFeedState(bool live) override;

  bool live() const;

 private:
  using Key = std::pair<std::string, std::string>;  // serial, selector

  ModelCache* const models_;
  const std::size_t capacity_;
  mutable std::mutex mu_;
  bool live_ = false;                    // guarded by mu_
  std::uint64_t generation_ = 0;         // guarded by mu_
  std::map<Key, std::int64_t> entries_;  // guarded by mu_
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_RESOLUTION_CACHE_H_
