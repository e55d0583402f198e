#include "registry/registry_factory.h"

#include <string>

#include "registry/postgres_registry.h"
#include "registry/sqlite_registry.h"

namespace gyrocomp {

absl::StatusOr<std::unique_ptr<ModelRegistry>> OpenRegistry(const std::string& location) {
  if (location.empty()) {
    return absl::InvalidArgumentError("registry location is empty");
  }
  if (IsPostgresLocation(location)) return OpenPostgresRegistry(location);
  return OpenSqliteRegistry(location);
}

std::string RedactRegistryLocation(const std::string& location) {
  if (!IsPostgresLocation(location)) return location;
  // postgresql://user:password@host/... : the password sits between the
  // first ':' after the scheme and the '@'.
  const std::size_t start = location.find("://") + 3;
  const std::size_t at = location.find('@', start);
  if (at == std::string::npos) return location;
  const std::size_t colon = location.find(':', start);
  if (colon == std::string::npos || colon > at) return location;
  return location.substr(0, colon + 1) + "***" + location.substr(at);
}

}  // namespace gyrocomp
