#include "server/engine/model_store.h"

#include <optional>
#include <utility>

#include "absl/strings/str_cat.h"

namespace gyrocomp {

ModelStore::ModelStore(std::unique_ptr<ModelRegistry> registry, std::size_t model_cache_capacity,
                       std::size_t resolution_cache_capacity)
    : registry_(std::move(registry)),
      cache_(registry_.get(), model_cache_capacity),
      resolutions_(&cache_, resolution_cache_capacity) {
  // UNIMPLEMENTED (SQLite) leaves the resolution cache off: every stream
  // then resolves its selector in the registry.
  (void)registry_->Watch(&resolutions_);
}

ModelStore::~ModelStore() {
  registry_.reset();  // stops the change feed before the caches go
}

absl::StatusOr<std::int64_t> ModelStore::ResolveVersion(const std::string& serial,
                                                        const VersionSelection& selection,
                                                        std::string* resolved_from) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  std::string selector;
  switch (selection.kind) {
    case VersionSelection::Kind::kVersion:
      if (selection.version < 1) {
        return absl::InvalidArgumentError(
            absl::StrCat("version ", selection.version, " is not a version number (1, 2, ...)"));
      }
      selector = absl::StrCat(selection.version);
      *resolved_from = absl::StrCat("version ", selection.version);
      break;
    case VersionSelection::Kind::kLatest:
      selector = "latest";
      *resolved_from = "latest";
      break;
    case VersionSelection::Kind::kAlias:
      if (absl::Status s = ValidateAlias(selection.alias); !s.ok()) return s;
      selector = selection.alias;
      *resolved_from = absl::StrCat("alias ", selection.alias);
      break;
  }
  const ResolutionCache::Lookup cached = resolutions_.Find(serial, selector);
  if (cached.version.has_value()) return *cached.version;
  absl::StatusOr<std::int64_t> version = registry_->Resolve(serial, selector);
  if (version.ok()) resolutions_.Insert(serial, selector, *version, cached.generation);
  return version;
}

absl::StatusOr<ResolvedModel> ModelStore::LoadModel(const std::string& serial,
                                                    const VersionSelection& selection) {
  ResolvedModel out;
  absl::StatusOr<std::int64_t> version = ResolveVersion(serial, selection, &out.resolved_from);
  if (!version.ok()) return version.status();
  out.version = *version;
  absl::StatusOr<std::shared_ptr<const Model>> model = cache_.Get(serial, *version);
  if (!model.ok()) return model.status();
  out.model = *std::move(model);
  return out;
}

absl::Status ModelStore::DeleteVersion(const std::string& serial, std::int64_t version) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  if (absl::Status s = registry_->DeleteVersion(serial, version); !s.ok()) return s;
  cache_.Erase(serial, version);
  return absl::OkStatus();
}

absl::StatusOr<double> ModelStore::ScaleFactorHzPerDegPerHour(const std::string& serial) {
  absl::StatusOr<std::optional<double>> scale = registry_->GetScaleFactor(serial);
  if (!scale.ok()) return scale.status();
  return scale->value_or(0.0);
}

}  // namespace gyrocomp
