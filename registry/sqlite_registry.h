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
  // false: PRAGMA synchronous=NORMAL. With WAL a committed call survives an
  // application crash; an OS crash or power cut may lose the last commits
  // (never corrupting the file). true: synchronous=FULL, which also fsyncs
  // the WAL on every commit so commits survive power loss (slower writes).
  bool synchronous_full = false;
  // How many times a call that still found the store busy after
  // busy_timeout_ms is retried before it returns UNAVAILABLE. >= 0.
  int max_busy_retries = 3;
  // Connections kept open for reuse (one is in use per concurrent call;
  // more are opened on demand and closed when returned). >= 1.
  int max_idle_connections = 4;
};

// Opens (creating and migrating as needed) the SQLite registry at `path`.
// The returned registry is safe to use from many threads; several registries
// (in this or other processes) may share one file.
//
// The database runs in WAL mode with foreign keys on; the file identifies
// itself with PRAGMA application_id 0x4759524F ("GYRO") and records its
// schema version in PRAGMA user_version. A missing file is created with mode
// 0600 (an existing file keeps its mode).
//
// INVALID_ARGUMENT for an empty path or out-of-range options; NOT_FOUND when
// the file is missing and !create_if_missing; FAILED_PRECONDITION when the
// file is not an SQLite database, is an SQLite database of another
// application (application_id, or tables without our application_id) or of
// a newer schema than this build knows (the file is then left untouched);
// UNAVAILABLE when the file or its directory cannot be created or opened, or
// stays locked.
absl::StatusOr<std::unique_ptr<ModelRegistry>> OpenSqliteRegistry(
    const std::string& path, const RegistryOptions& options = {});

}  // namespace gyrocomp

#endif  // GYROCOMP_REGISTRY_SQLITE_REGISTRY_H_
