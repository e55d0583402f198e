#include "registry/migrate/sqlite_to_postgres.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "SQLiteCpp/Database.h"
#include "SQLiteCpp/Statement.h"
#include "absl/strings/str_cat.h"
#include "registry/migrate/registry_tables.h"
#include "registry/migrate/table_checksum.h"
#include "registry/migrate/table_scan.h"
#include "registry/postgres_connection.h"
#include "registry/postgres_registry.h"
#include "registry/sqlite_error.h"
#include "registry/sqlite_registry.h"

namespace gyrocomp::registry_migrate {
namespace {

// PostgreSQL's numbered parameters, cast to the column's type.
std::string PgInsertSql(const Table& t) {
  return InsertSql(t, [](std::size_t i, Kind kind) {
    const char* type = kind == Kind::kText     ? "text"
                       : kind == Kind::kBytes  ? "bytea"
                       : kind == Kind::kDouble ? "float8"
                                               : "bigint";
    return absl::StrCat("$", i + 1, "::", type);
  });
}

// Copies one table's rows from the source snapshot into the target
// transaction, hashing them on the way.
absl::Status CopyRows(SQLite::Database& source, PgConnection& target, const Table& t,
                      TableCopy* copy) {
  TableChecksum sum;
  const std::string insert = PgInsertSql(t);
  const std::string what = absl::StrCat("copy ", t.name);
  absl::Status status = registry_internal::GuardSqlite(what, [&]() -> absl::Status {
    SQLite::Statement rows(source, SelectSql(t));
    while (rows.executeStep()) {
      PgParams params;
      std::vector<std::string> held;  // bytes outlive the insert
      held.reserve(t.columns.size());
      for (int i = 0; i < static_cast<int>(t.columns.size()); ++i) {
        const SQLite::Column value = rows.getColumn(i);
        if (t.columns[i].kind == Kind::kText || t.columns[i].kind == Kind::kBytes) {
          held.push_back(SqliteBytes(value));
          params.Bytes(held.back());
        } else if (t.columns[i].kind == Kind::kDouble) {
          params.Double(value.getDouble());
        } else if (value.isNull()) {
          params.OptionalInt64(std::nullopt);
        } else {
          params.Int64(value.getInt64());
        }
      }
      HashSqliteRow(rows, t, &sum);
      absl::StatusOr<PgResult> inserted = target.RunSql(insert.c_str(), params, what);
      if (!inserted.ok()) return inserted.status();
    }
    return absl::OkStatus();
  });
  if (!status.ok()) return status;
  copy->table = t.name;
  copy->rows = sum.rows();
  copy->source_sha256 = sum.FinishHex();
  return absl::OkStatus();
}

// Reads a table back from the target and compares its checksum with the
// source's.
absl::Status ChecksumTarget(PgConnection& target, const Table& t, TableCopy* copy) {
  TableChecksum sum;
  absl::Status scanned =
      ScanPgTable(target, t, absl::StrCat("verify ", t.name), [&](const PgResult& r, int i) {
        HashPgRow(r, i, t, &sum);
        return absl::OkStatus();
      });
  if (!scanned.ok()) return scanned;
  return FinishTargetChecksum(sum, copy);
}

absl::Status CheckSource(const std::string& sqlite_path) {
  if (!std::filesystem::exists(sqlite_path)) {
    return absl::NotFoundError(absl::StrCat("no registry file ", sqlite_path));
  }
  RegistryOptions options;
  options.create_if_missing = false;
  absl::StatusOr<std::unique_ptr<ModelRegistry>> source = OpenSqliteRegistry(sqlite_path, options);
  if (!source.ok()) return source.status();
  return (*source)->CheckIntegrity();
}

}  // namespace

absl::StatusOr<MigrationReport> MigrateSqliteToPostgres(const std::string& sqlite_path,
                                                        const std::string& conninfo) {
  if (absl::Status s = CheckSource(sqlite_path); !s.ok()) return s;
  // Creates (or checks) the target schema.
  if (absl::StatusOr<std::unique_ptr<ModelRegistry>> target = OpenPostgresRegistry(conninfo);
      !target.ok()) {
    return target.status();
  }
  absl::StatusOr<std::unique_ptr<PgConnection>> pg = PgConnection::Connect(conninfo, {});
  if (!pg.ok()) return pg.status();
  absl::StatusOr<PgTransaction> tx = PgTransaction::Begin(**pg, "migrate");
  if (!tx.ok()) return tx.status();
  // Replicas may already run against the target: keep their writes out.
  if (absl::StatusOr<PgResult> r =
          (*pg)->Exec("LOCK TABLE gyros, model_versions, aliases, alias_history, "
                      "scale_factor_history, drift_alarms IN SHARE ROW EXCLUSIVE MODE",
                      "migrate");
      !r.ok()) {
    return r.status();
  }
  absl::StatusOr<PgResult> existing =
      (*pg)->RunSql("SELECT count(*) FROM gyros", PgParams(), "migrate");
  if (!existing.ok()) return existing.status();
  if (absl::Status s = CheckTargetEmpty(existing->Int64(0, 0)); !s.ok()) return s;

  MigrationReport report;
  absl::Status copied = registry_internal::GuardSqlite("read source", [&]() -> absl::Status {
    SQLite::Database source(sqlite_path, SQLite::OPEN_READONLY);
    // One snapshot of every table (WAL keeps it while writers go on).
    source.exec("BEGIN");
    for (const Table& t : Tables()) {
      TableCopy copy;
      if (absl::Status s = CopyRows(source, **pg, t, &copy); !s.ok()) {
        return s;
      }
      report.tables.push_back(std::move(copy));
    }
    source.exec("COMMIT");
    return absl::OkStatus();
  });
  if (!copied.ok()) return copied;
  // New history rows continue after the copied ids.
  for (const char* sql : {"SELECT setval(pg_get_serial_sequence('alias_history', 'id'), "
                          "COALESCE(MAX(id), 0) + 1, false) FROM alias_history",
                          "SELECT setval(pg_get_serial_sequence('scale_factor_history', 'id'), "
                          "COALESCE(MAX(id), 0) + 1, false) FROM scale_factor_history",
                          "SELECT setval(pg_get_serial_sequence('drift_alarms', 'id'), "
                          "COALESCE(MAX(id), 0) + 1, false) FROM drift_alarms"}) {
    if (absl::StatusOr<PgResult> r = (*pg)->Exec(sql, "migrate"); !r.ok()) {
      return r.status();
    }
  }
  for (std::size_t i = 0; i < Tables().size(); ++i) {
    if (absl::Status s = ChecksumTarget(**pg, Tables()[i], &report.tables[i]); !s.ok()) {
      return s;
    }
  }
  if (absl::Status s = tx->Commit("migrate"); !s.ok()) return s;
  return report;
}

}  // namespace gyrocomp::registry_migrate
