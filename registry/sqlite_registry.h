#ifndef GYROCOMP_REGISTRY_SQLITE_REGISTRY_H_
#define GYROCOMP_REGISTRY_SQLITE_REGISTRY_H_

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "registry/model_registry.h"

namespace gyrocomp {

struct RegistryOptions {
  // Milliseconds a writer waits for the lock before UNAVAILABLE.
  int busy_timeout_ms = 5000;
  // Create the file (mode 0600) and parent directory when missing.
  bool create_if_missing = true;
};

// Opens (creating and migrating as needed) the SQLite registry at `path`.
// FAILED_PRECONDITION when the file is an SQLite database of another
// application (application_id) or of a newer schema than this build knows.
absl::StatusOr<std::unique_ptr<ModelRegistry>> OpenSqliteRegistry(
    const std::string& path, const RegistryOptions& options = {});

}  // namespace gyrocomp

#endif  // GYROCOMP_REGISTRY_SQLITE_REGISTRY_H_
