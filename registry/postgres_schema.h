#ifndef GYROCOMP_REGISTRY_POSTGRES_SCHEMA_H_
#define GYROCOMP_REGISTRY_POSTGRES_SCHEMA_H_

// The registry's PostgreSQL schema and its migrations. Internal to the
// registry library (tests include it for the constants).
//
// Same tables as the SQLite schema (registry/sqlite_schema.h), in the
// connection's current schema (search_path): gyros, model_versions, aliases,
// alias_history, scale_factor_history (schema 2, with gyros.scale_factor),
// plus gyrocomp_meta(key, value) holding
//   application = kPostgresApplication  (what SQLite's application_id says)
//   schema_version = N                  (what SQLite's user_version says)
// Serials and aliases are text COLLATE "C" (byte order, as in SQLite); the
// free-text fields and the model are bytea, so every byte round-trips.
// Times are bigint microseconds since the Unix epoch, UTC.

#include <string>

#include "absl/status/status.h"
#include "registry/postgres_connection.h"

namespace gyrocomp::registry_internal {

inline constexpr char kPostgresApplication[] = "gyrocomp-registry";
// The newest schema this build knows (= number of migration steps).
inline constexpr int kPostgresSchemaVersion = 4;
// NOTIFY channel of registry changes (registry/registry_change.h).
inline constexpr char kChangeChannel[] = "gyrocomp_registry";

// Checks that the database is either free of our table names or a registry
// of a schema this build knows, then applies the missing migration steps in
// one transaction under an advisory lock, so concurrent openers (replicas
// starting together) migrate exactly once. Nothing is modified when the
// check fails.
// FAILED_PRECONDITION: tables named like ours without gyrocomp_meta, another
// application's gyrocomp_meta, or a newer schema. UNAVAILABLE when the
// server goes away meanwhile.
absl::Status CheckAndMigratePostgres(PgConnection& connection);

}  // namespace gyrocomp::registry_internal

#endif  // GYROCOMP_REGISTRY_POSTGRES_SCHEMA_H_
