#ifndef GYROCOMP_REGISTRY_MIGRATE_POSTGRES_TO_SQLITE_H_
#define GYROCOMP_REGISTRY_MIGRATE_POSTGRES_TO_SQLITE_H_

#include <string>

#include "absl/status/statusor.h"
#include "registry/migrate/sqlite_to_postgres.h"

namespace gyrocomp::registry_migrate {

// The way back: copies every gyro, version, alias and history row of the
// PostgreSQL registry at `conninfo` into the SQLite registry file
// `sqlite_path` (created when missing; it must hold no gyros), keeping
// version numbers, next-version counters, times and history ids.
//
// The source is read in one REPEATABLE READ snapshot after its integrity
// check (replicas may keep running; what they write later is not copied).
// The target is written in one transaction that reads every table back and
// compares checksums with the source before it commits: either everything
// arrives intact or nothing is written (a target file this call created is
// removed again).
//
// FAILED_PRECONDITION when the database is not a gyrocomp registry or the
// target file already holds gyros (or is not a registry); DATA_LOSS when the
// source fails its integrity check or a checksum differs; UNAVAILABLE when
// the PostgreSQL server cannot be reached.
absl::StatusOr<MigrationReport> MigratePostgresToSqlite(const std::string& conninfo,
                                                        const std::string& sqlite_path);

}  // namespace gyrocomp::registry_migrate

#endif  // GYROCOMP_REGISTRY_MIGRATE_POSTGRES_TO_SQLITE_H_
