#ifndef GYROCOMP_SERVER_ENGINE_MODEL_STORE_H_
#define GYROCOMP_SERVER_ENGINE_MODEL_STORE_H_

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/model/model.h"
#include "registry/model_registry.h"
#include "server/engine/model_cache.h"
#include "server/engine/resolution_cache.h"
#include "server/engine/version_selection.h"

namespace gyrocomp {

// A model chosen by a selector.
struct ResolvedModel {
  std::int64_t version = 0;
  std::string resolved_from;  // "alias production", "version 3", "latest"
  std::shared_ptr<const Model> model;
};

// The registry as the server uses it: the one way the services reach
// stored models. Selectors resolve through the resolution cache, models
// load through the decoded-model cache, and a deletion drops the version
// from the cache. The registry's reads and alias moves pass through as
// they are (the registry validates serials and aliases itself).
//
// Thread-safe.
class ModelStore {
 public:
  // REQUIRES: registry != nullptr; capacities >= 1. Subscribes the
  // resolution cache to the registry's change feed when it has one
  // (PostgreSQL), which keeps it coherent with other replicas' writes.
  ModelStore(std::unique_ptr<ModelRegistry> registry, std::size_t model_cache_capacity,
             std::size_t resolution_cache_capacity);
  // Stops the change feed (closes the registry) before the caches go.
  ~ModelStore();

  ModelRegistry& registry() { return *registry_; }

  // The gyro's scale factor from the registry, Hz of beat frequency per
  // deg/h; 0 when it has none. NOT_FOUND for an unknown serial.
  absl::StatusOr<double> ScaleFactorHzPerDegPerHour(const std::string& serial);

  // The version a selector picks; *resolved_from says how ("alias
  // production", "version 3", "latest"). INVALID_ARGUMENT for a malformed
  // serial, alias or version number, NOT_FOUND for an unknown serial,
  // version or alias.
  absl::StatusOr<std::int64_t> ResolveVersion(const std::string& serial,
                                              const VersionSelection& selection,
                                              std::string* resolved_from);

  // Resolves a selector and loads the model through the cache. Errors as
  // ResolveVersion, or the registry's and the codec's.
  absl::StatusOr<ResolvedModel> LoadModel(const std::string& serial,
                                          const VersionSelection& selection);

  // A version as stored (info and encoded bytes), through the model cache
  // that Compensate streams use: a cached version reads nothing from the
  // registry. NOT_FOUND for an unknown serial or version.
  absl::StatusOr<std::shared_ptr<const StoredModel>> StoredVersion(const std::string& serial,
                                                                   std::int64_t version) {
    return cache_.GetStored(serial, version);
  }

  // Deletes a version (FAILED_PRECONDITION while aliased) and drops it from
  // the cache. INVALID_ARGUMENT for a malformed serial.
  absl::Status DeleteVersion(const std::string& serial, std::int64_t version);

  // ModelRegistry's reads and writes of the same names (registry/model_registry.h).
  absl::StatusOr<Page<GyroInfo>> ListGyros(const PageRequest& page) {
    return registry_->ListGyros(page);
  }
  absl::StatusOr<Page<ModelVersionInfo>> ListModels(const std::string& serial,
                                                    const PageRequest& page) {
    return registry_->ListModels(serial, page);
  }
  absl::StatusOr<StoredModel> GetVersion(const std::string& serial, std::int64_t version,
                                         bool include_model) {
    return registry_->GetVersion(serial, version, include_model);
  }
  absl::StatusOr<ModelVersionInfo> PutVersion(const NewModelVersion& version) {
    return registry_->PutVersion(version);
  }
  absl::StatusOr<AliasEvent> SetAlias(const std::string& serial, const std::string& alias,
                                      std::int64_t version,
                                      std::optional<std::int64_t> expected_version,
                                      const std::string& actor) {
    return registry_->SetAlias(serial, alias, version, expected_version, actor);
  }
  absl::StatusOr<std::vector<AliasInfo>> ListAliases(const std::string& serial) {
    return registry_->ListAliases(serial);
  }
  absl::StatusOr<std::vector<AliasEvent>> AliasHistory(const std::string& serial,
                                                       const std::string& alias) {
    return registry_->AliasHistory(serial, alias);
  }

  ModelCache::Stats cache_stats() const { return cache_.stats(); }
  // True while resolutions are cached, i.e. the registry's change feed is
  // live (never with SQLite).
  bool resolution_cache_live() const { return resolutions_.live(); }

 private:
  std::unique_ptr<ModelRegistry> registry_;
  ModelCache cache_;
  ResolutionCache resolutions_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_MODEL_STORE_H_
