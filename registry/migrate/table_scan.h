#ifndef GYROCOMP_REGISTRY_MIGRATE_TABLE_SCAN_H_
#define GYROCOMP_REGISTRY_MIGRATE_TABLE_SCAN_H_

// Reading one registry table's rows on either backend, for copying and for
// checksumming (registry/migrate/table_checksum.h) alike.

#include <functional>

#include "SQLiteCpp/Database.h"
#include "SQLiteCpp/Statement.h"
#include "absl/status/status.h"
#include "absl/strings/string_view.h"
#include "registry/migrate/registry_tables.h"
#include "registry/migrate/table_checksum.h"
#include "registry/postgres_connection.h"

namespace gyrocomp::registry_migrate {

// The PostgreSQL client types both directions of the migration use.
using registry_internal::PgConnection;
using registry_internal::PgParams;
using registry_internal::PgResult;
using registry_internal::PgTransaction;

// Calls row(result, i) for every row of `t` in primary-key order, read
// through a cursor 64 rows at a time (models are not all in memory at
// once). REQUIRES: `c` is inside a transaction. Stops at the first error.
absl::Status ScanPgTable(PgConnection& c, const Table& t, absl::string_view what,
                         const std::function<absl::Status(const PgResult&, int)>& row);

// Adds row `i` of `r` (t's columns, in order) to `sum` and ends the row.
void HashPgRow(const PgResult& r, int i, const Table& t, TableChecksum* sum);

// Adds the current row of `q` (t's columns, in order) to `sum` and ends the
// row.
void HashSqliteRow(SQLite::Statement& q, const Table& t, TableChecksum* sum);

// The bytes of an SQLite text or blob value (empty for NULL).
std::string SqliteBytes(const SQLite::Column& column);

}  // namespace gyrocomp::registry_migrate

#endif  // GYROCOMP_REGISTRY_MIGRATE_TABLE_SCAN_H_
