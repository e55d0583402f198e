#ifndef GYROCOMP_REGISTRY_SQLITE_SCHEMA_H_
#define GYROCOMP_REGISTRY_SQLITE_SCHEMA_H_

// The registry's on-disk schema and its migrations. Internal to the registry
// library (tests include it for the constants).
//
// Tables (times are INTEGER microseconds since the Unix epoch, UTC):
//   gyros(serial PK, created_at, next_version, scale_factor)
//     next_version is the per-gyro counter that PutVersion draws from; it
//     only grows, so a deleted version number is never handed out again.
//     scale_factor (schema 2) is Hz per deg/h as text, '' for none.
//   model_versions(serial FK gyros, version, recipe, report_json,
//                  data_fingerprint, station, notes, parent_version,
//                  created_at, size, model BLOB, UNIQUE(serial, version))
//     model is the last column so that metadata reads never walk the blob's
//     overflow pages.
//   aliases(serial, alias, version, updated_at, PK(serial, alias),
//           FK(serial, version) -> model_versions)
//   alias_history(id INTEGER PK AUTOINCREMENT, serial FK gyros, alias,
//                 from_version, to_version, actor, at)
//   scale_factor_history(id INTEGER PK AUTOINCREMENT, serial FK gyros,
//                        from_scale_factor, to_scale_factor, actor, at)
//     (schema 2; the values as in gyros.scale_factor)
//
// The file identifies itself with PRAGMA application_id = kApplicationId and
// records the schema version in PRAGMA user_version; migration step N moves
// user_version from N-1 to N.

#include <cstdint>
#include <string>

#include "SQLiteCpp/Database.h"
#include "absl/status/status.h"

namespace gyrocomp::registry_internal {

// 'GYRO' in ASCII.
inline constexpr std::int32_t kApplicationId = 0x4759524F;
// The newest schema this build knows (= number of migration steps).
inline constexpr int kSchemaVersion = 4;

// Checks that `db` (an open read-write connection to `path`) is either an
// empty file or a registry of a schema this build knows, switches it to WAL
// and applies the missing migration steps in one IMMEDIATE transaction, so
// concurrent openers migrate exactly once. The file is not modified when
// the check fails.
// FAILED_PRECONDITION: another application's database (application_id, or
// tables without an application_id), a newer schema, or a file that is not
// an SQLite database. UNAVAILABLE when the file stays locked. INTERNAL when
// WAL cannot be enabled.
absl::Status CheckAndMigrate(SQLite::Database& db, const std::string& path);

}  // namespace gyrocomp::registry_internal

#endif  // GYROCOMP_REGISTRY_SQLITE_SCHEMA_H_
