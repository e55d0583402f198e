#ifndef GYROCOMP_REGISTRY_MIGRATE_SQLITE_TO_POSTGRES_H_
#define GYROCOMP_REGISTRY_MIGRATE_SQLITE_TO_POSTGRES_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "registry/migrate/table_checksum.h"

namespace gyrocomp::registry_migrate {

struct MigrationReport {
  std::vector<TableCopy> tables;  // gyros, model_versions, aliases, alias_history
};

// Copies every gyro, version (model bytes included), alias and history row
// of the SQLite registry at `sqlite_path` into the PostgreSQL registry at
// `conninfo` (its schema is created when missing), keeping version numbers,
// next-version counters, times and history ids, so the target behaves
// exactly as the source did.
//
// The source is read in one snapshot after its integrity check; the target
// is written in one transaction that first locks the registry tables
// against concurrent writers, then reads every table back and compares
// checksums with the source before it commits: either everything arrives
// intact or nothing is written.
//
// NOT_FOUND when the file is missing; FAILED_PRECONDITION when the target
// already holds gyros, or either side is not a gyrocomp registry; DATA_LOSS
// when the source fails its integrity check or a checksum differs;
// UNAVAILABLE when the PostgreSQL server cannot be reached.
absl::StatusOr<MigrationReport> MigrateSqliteToPostgres(const std::string& sqlite_path,
                                                        const std::string& conninfo);

}  // namespace gyrocomp::registry_migrate

#endif  // GYROCOMP_REGISTRY_MIGRATE_SQLITE_TO_POSTGRES_H_
