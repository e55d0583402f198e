#ifndef GYROCOMP_REGISTRY_REGISTRY_FACTORY_H_
#define GYROCOMP_REGISTRY_REGISTRY_FACTORY_H_

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "registry/model_registry.h"

namespace gyrocomp {

// Opens the registry a location names: a "postgresql://..." (or
// "postgres://...") URI opens the PostgreSQL backend
// (registry/postgres_registry.h) with default options; anything else is an
// SQLite file path (registry/sqlite_registry.h). Errors of the backend's
// opener; INVALID_ARGUMENT for an empty location.
absl::StatusOr<std::unique_ptr<ModelRegistry>> OpenRegistry(const std::string& location);

// The location with any password replaced by "***", for logs and messages.
std::string RedactRegistryLocation(const std::string& location);

}  // namespace gyrocomp

#endif  // GYROCOMP_REGISTRY_REGISTRY_FACTORY_H_
