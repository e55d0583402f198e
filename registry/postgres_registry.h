#ifndef GYROCOMP_REGISTRY_POSTGRES_REGISTRY_H_
#define GYROCOMP_REGISTRY_POSTGRES_REGISTRY_H_

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "registry/model_registry.h"

namespace gyrocomp {

struct PostgresRegistryOptions {
  // Seconds to wait for a connection to the server (libpq
  // connect_timeout) unless the connection string sets its own. >= 1.
  int connect_timeout_s = 5;
  // Milliseconds one statement may run (or wait for a lock) before the
  // server cancels it and the call is retried or fails UNAVAILABLE. >= 1.
  int statement_timeout_ms = 10000;
  // How many times a call that failed transiently (connection lost before
  // COMMIT, serialization failure, deadlock, timeout) is retried on a fresh
  // connection before it returns UNAVAILABLE. >= 0.
  int max_retries = 3;
  // Connections kept open for reuse (one is in use per concurrent call;
  // more are opened on demand and closed when returned). >= 1.
  int max_idle_connections = 4;
};

// Opens (creating and migrating the tables as needed) the registry in the
// PostgreSQL database named by `conninfo`, a libpq connection URI
// ("postgresql://user@host:5432/dbname?sslmode=require") or key=value
// string. Several registries in this and other processes (server replicas)
// may share one database: versions, aliases and history stay consistent
// across them, and Watch() delivers the changes of all of them (LISTEN /
// NOTIFY on channel "gyrocomp_registry").
//
// Every write is one transaction; concurrent PutVersion calls for one
// serial (from any replica) serialize on the gyro's row, so they get
// distinct consecutive versions. A COMMIT whose reply is lost with the
// connection returns UNKNOWN (the write may or may not be stored) and is
// never retried blindly.
//
// INVALID_ARGUMENT for a malformed conninfo or out-of-range options;
// UNAVAILABLE when the server cannot be reached; PERMISSION_DENIED when
// authentication fails; FAILED_PRECONDITION for a database holding another
// application's tables of the same names, or a newer schema.
absl::StatusOr<std::unique_ptr<ModelRegistry>> OpenPostgresRegistry(
    const std::string& conninfo, const PostgresRegistryOptions& options = {});

// True when `location` names a PostgreSQL database (starts with
// "postgresql://" or "postgres://") rather than an SQLite file.
bool IsPostgresLocation(const std::string& location);

}  // namespace gyrocomp

#endif  // GYROCOMP_REGISTRY_POSTGRES_REGISTRY_H_
