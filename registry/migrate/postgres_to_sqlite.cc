#include "registry/migrate/postgres_to_sqlite.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "SQLiteCpp/Database.h"
#include "SQLiteCpp/Statement.h"
#include "SQLiteCpp/Transaction.h"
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

// SQLite's positional parameters.
std::string SqliteInsertSql(const Table& t) {
  return InsertSql(t, [](std::size_t, Kind) { return std::string("?"); });
}

// Copies one table's rows from the source snapshot into the target
// transaction, hashing them on the way.
absl::Status CopyRows(PgConnection& source, SQLite::Database& target, const Table& t,
                      TableCopy* copy) {
  TableChecksum sum;
  SQLite::Statement insert(target, SqliteInsertSql(t));
  absl::Status scanned =
      ScanPgTable(source, t, absl::StrCat("copy ", t.name), [&](const PgResult& r, int row) {
        insert.reset();
        insert.clearBindings();
        for (int i = 0; i < static_cast<int>(t.columns.size()); ++i) {
          const Kind kind = t.columns[i].kind;
          if (kind == Kind::kText || kind == Kind::kBytes) {
            // TEXT columns as the registry writes them; the model is a BLOB.
            const std::string bytes = r.Bytes(row, i);
            if (std::string(t.columns[i].name) == "model") {
              insert.bind(i + 1, bytes.data(), static_cast<int>(bytes.size()));
            } else {
              insert.bind(i + 1, bytes);
            }
          } else if (kind == Kind::kDouble) {
            insert.bind(i + 1, r.Double(row, i));
          } else if (std::optional<std::int64_t> v = r.OptionalInt64(row, i); v.has_value()) {
            insert.bind(i + 1, static_cast<std::int64_t>(*v));
          } else {
            insert.bind(i + 1);  // NULL
          }
        }
        insert.exec();
        HashPgRow(r, row, t, &sum);
        return absl::OkStatus();
      });
  if (!scanned.ok()) return scanned;
  copy->table = t.name;
  copy->rows = sum.rows();
  copy->source_sha256 = sum.FinishHex();
  return absl::OkStatus();
}

// Reads a table back from the target and compares its checksum with the
// source's.
absl::Status ChecksumTarget(SQLite::Database& target, const Table& t, TableCopy* copy) {
  TableChecksum sum;
  SQLite::Statement rows(target, SelectSql(t));
  while (rows.executeStep()) HashSqliteRow(rows, t, &sum);
  return FinishTargetChecksum(sum, copy);
}

// The database must already be a gyrocomp registry (opening it would
// otherwise create the tables in someone else's database); then the
// registry's own checks.
absl::Status CheckSource(const std::string& conninfo) {
  absl::StatusOr<std::unique_ptr<PgConnection>> pg = PgConnection::Connect(conninfo, {});
  if (!pg.ok()) return pg.status();
  absl::StatusOr<PgResult> meta =
      (*pg)->Exec("SELECT to_regclass('gyrocomp_meta') IS NOT NULL", "check source");
  if (!meta.ok()) return meta.status();
  if (meta->Text(0, 0) != "t") {
    return absl::FailedPreconditionError(
        "the source database holds no gyrocomp registry (no gyrocomp_meta table)");
  }
  absl::StatusOr<std::unique_ptr<ModelRegistry>> source = OpenPostgresRegistry(conninfo);
  if (!source.ok()) return source.status();
  return (*source)->CheckIntegrity();
}

absl::StatusOr<MigrationReport> Copy(const std::string& conninfo, const std::string& sqlite_path) {
  // Creates (or checks) the target schema.
  {
    absl::StatusOr<std::unique_ptr<ModelRegistry>> target = OpenSqliteRegistry(sqlite_path);
    if (!target.ok()) return target.status();
    absl::StatusOr<RegistrySize> size = (*target)->Size();
    if (!size.ok()) return size.status();
    if (absl::Status s = CheckTargetEmpty(size->gyros); !s.ok()) return s;
  }
  absl::StatusOr<std::unique_ptr<PgConnection>> pg = PgConnection::Connect(conninfo, {});
  if (!pg.ok()) return pg.status();
  // One snapshot of every table while replicas go on writing.
  absl::StatusOr<PgTransaction> tx = PgTransaction::BeginSnapshot(**pg, "migrate");
  if (!tx.ok()) return tx.status();
  MigrationReport report;
  absl::Status copied = registry_internal::GuardSqlite("write target", [&]() -> absl::Status {
    SQLite::Database target(sqlite_path, SQLite::OPEN_READWRITE);
    SQLite::Transaction write(target, SQLite::TransactionBehavior::IMMEDIATE);
    for (const Table& t : Tables()) {
      TableCopy copy;
      if (absl::Status s = CopyRows(**pg, target, t, &copy); !s.ok()) return s;
      report.tables.push_back(std::move(copy));
    }
    for (std::size_t i = 0; i < Tables().size(); ++i) {
      if (absl::Status s = ChecksumTarget(target, Tables()[i], &report.tables[i]); !s.ok()) {
        return s;
      }
    }
    write.commit();
    return absl::OkStatus();
  });
  if (!copied.ok()) return copied;
  return report;
}

}  // namespace

absl::StatusOr<MigrationReport> MigratePostgresToSqlite(const std::string& conninfo,
                                                        const std::string& sqlite_path) {
  if (absl::Status s = CheckSource(conninfo); !s.ok()) return s;
  const bool existed = std::filesystem::exists(sqlite_path);
  absl::StatusOr<MigrationReport> report = Copy(conninfo, sqlite_path);
  if (!report.ok() && !existed) {
    std::error_code ec;
    for (const char* suffix : {"", "-wal", "-shm"}) {
      std::filesystem::remove(sqlite_path + suffix, ec);
    }
  }
  return report;
}

}  // namespace gyrocomp::registry_migrate
