#include "registry/migrate/sqlite_to_postgres.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "SQLiteCpp/Database.h"
#include "SQLiteCpp/Statement.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "registry/migrate/table_checksum.h"
#include "registry/postgres_connection.h"
#include "registry/postgres_registry.h"
#include "registry/sqlite_error.h"
#include "registry/sqlite_registry.h"

namespace gyrocomp::registry_migrate {
namespace {

using registry_internal::PgConnection;
using registry_internal::PgParams;
using registry_internal::PgResult;
using registry_internal::PgTransaction;

enum class Kind { kInt, kOptionalInt, kText, kBytes };

struct Column {
  const char* name;
  Kind kind;
};

struct Table {
  const char* name;
  std::vector<Column> columns;
  const char* order_by;
};

// The registry schema (both backends), in foreign-key order.
const std::vector<Table>& Tables() {
  static const auto* const tables = new std::vector<Table>{
      {"gyros",
       {{"serial", Kind::kText},
        {"created_at", Kind::kInt},
        {"next_version", Kind::kInt}},
       "serial"},
      {"model_versions",
       {{"serial", Kind::kText},
        {"version", Kind::kInt},
        {"recipe", Kind::kBytes},
        {"report_json", Kind::kBytes},
        {"data_fingerprint", Kind::kBytes},
        {"station", Kind::kBytes},
        {"notes", Kind::kBytes},
        {"parent_version", Kind::kOptionalInt},
        {"created_at", Kind::kInt},
        {"size", Kind::kInt},
        {"model", Kind::kBytes}},
       "serial, version"},
      {"aliases",
       {{"serial", Kind::kText},
        {"alias", Kind::kText},
        {"version", Kind::kInt},
        {"updated_at", Kind::kInt}},
       "serial, alias"},
      {"alias_history",
       {{"id", Kind::kInt},
        {"serial", Kind::kText},
        {"alias", Kind::kText},
        {"from_version", Kind::kOptionalInt},
        {"to_version", Kind::kOptionalInt},
        {"actor", Kind::kBytes},
        {"at", Kind::kInt}},
       "id"},
  };
  return *tables;
}

std::string ColumnList(const Table& t) {
  std::vector<std::string> names;
  for (const Column& c : t.columns) names.push_back(c.name);
  return absl::StrJoin(names, ", ");
}

std::string SelectSql(const Table& t) {
  return absl::StrCat("SELECT ", ColumnList(t), " FROM ", t.name, " ORDER BY ",
                      t.order_by);
}

std::string InsertSql(const Table& t) {
  std::vector<std::string> values;
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    const Kind kind = t.columns[i].kind;
    const char* type = kind == Kind::kText    ? "text"
                       : kind == Kind::kBytes ? "bytea"
                                              : "bigint";
    values.push_back(absl::StrCat("$", i + 1, "::", type));
  }
  return absl::StrCat("INSERT INTO ", t.name, " (", ColumnList(t), ") VALUES (",
                      absl::StrJoin(values, ", "), ")");
}

std::string SqliteBytes(const SQLite::Column& column) {
  const void* data = column.getBlob();
  const int size = column.getBytes();
  if (data == nullptr || size <= 0) return std::string();
  return std::string(static_cast<const char*>(data),
                     static_cast<std::size_t>(size));
}

// Copies one table's rows from the source snapshot into the target
// transaction, hashing them on the way.
absl::Status CopyRows(SQLite::Database& source, PgConnection& target,
                      const Table& t, TableCopy* copy) {
  TableChecksum sum;
  const std::string insert = InsertSql(t);
  const std::string what = absl::StrCat("copy ", t.name);
  absl::Status status =
      registry_internal::GuardSqlite(what, [&]() -> absl::Status {
        SQLite::Statement rows(source, SelectSql(t));
        while (rows.executeStep()) {
          PgParams params;
          std::vector<std::string> held;  // bytes outlive the insert
          held.reserve(t.columns.size());
          for (int i = 0; i < static_cast<int>(t.columns.size()); ++i) {
            const SQLite::Column value = rows.getColumn(i);
            switch (t.columns[i].kind) {
              case Kind::kInt:
                sum.AddInt(value.getInt64());
                params.Int64(value.getInt64());
                break;
              case Kind::kOptionalInt:
                if (value.isNull()) {
                  sum.AddNull();
                  params.OptionalInt64(std::nullopt);
                } else {
                  sum.AddInt(value.getInt64());
                  params.Int64(value.getInt64());
                }
                break;
              case Kind::kText:
              case Kind::kBytes:
                held.push_back(SqliteBytes(value));
                sum.AddBytes(held.back());
                params.Bytes(held.back());
                break;
            }
          }
          sum.EndRow();
          absl::StatusOr<PgResult> inserted =
              target.RunSql(insert.c_str(), params, what);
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

// Reads a table back from the target (through a cursor, 64 rows at a time,
// so models are not all in memory at once) and hashes it.
absl::Status ChecksumTarget(PgConnection& target, const Table& t,
                            TableCopy* copy) {
  const std::string what = absl::StrCat("verify ", t.name);
  const std::string declare =
      absl::StrCat("DECLARE verify NO SCROLL CURSOR FOR ", SelectSql(t));
  if (absl::StatusOr<PgResult> r = target.Exec(declare.c_str(), what);
      !r.ok()) {
    return r.status();
  }
  TableChecksum sum;
  for (;;) {
    absl::StatusOr<PgResult> batch =
        target.RunSql("FETCH 64 FROM verify", PgParams(), what);
    if (!batch.ok()) return batch.status();
    if (batch->rows() == 0) break;
    for (int row = 0; row < batch->rows(); ++row) {
      for (int i = 0; i < static_cast<int>(t.columns.size()); ++i) {
        switch (t.columns[i].kind) {
          case Kind::kInt:
          case Kind::kOptionalInt:
            sum.AddOptionalInt(batch->OptionalInt64(row, i));
            break;
          case Kind::kText:
          case Kind::kBytes:
            sum.AddBytes(batch->Bytes(row, i));
            break;
        }
      }
      sum.EndRow();
    }
  }
  if (absl::StatusOr<PgResult> r = target.Exec("CLOSE verify", what); !r.ok()) {
    return r.status();
  }
  copy->target_sha256 = sum.FinishHex();
  if (sum.rows() != copy->rows || copy->target_sha256 != copy->source_sha256) {
    return absl::DataLossError(absl::StrCat(
        t.name, " differs after the copy: source ", copy->rows, " rows sha256 ",
        copy->source_sha256, ", target ", sum.rows(), " rows sha256 ",
        copy->target_sha256, "; nothing was committed"));
  }
  return absl::OkStatus();
}

absl::Status CheckSource(const std::string& sqlite_path) {
  if (!std::filesystem::exists(sqlite_path)) {
    return absl::NotFoundError(absl::StrCat("no registry file ", sqlite_path));
  }
  RegistryOptions options;
  options.create_if_missing = false;
  absl::StatusOr<std::unique_ptr<ModelRegistry>> source =
      OpenSqliteRegistry(sqlite_path, options);
  if (!source.ok()) return source.status();
  return (*source)->CheckIntegrity();
}

}  // namespace

absl::StatusOr<MigrationReport> MigrateSqliteToPostgres(
    const std::string& sqlite_path, const std::string& conninfo) {
  if (absl::Status s = CheckSource(sqlite_path); !s.ok()) return s;
  // Creates (or checks) the target schema.
  if (absl::StatusOr<std::unique_ptr<ModelRegistry>> target =
          OpenPostgresRegistry(conninfo);
      !target.ok()) {
    return target.status();
  }
  absl::StatusOr<std::unique_ptr<PgConnection>> pg =
      PgConnection::Connect(conninfo, {});
  if (!pg.ok()) return pg.status();
  absl::StatusOr<PgTransaction> tx = PgTransaction::Begin(**pg, "migrate");
  if (!tx.ok()) return tx.status();
  // Replicas may already run against the target: keep their writes out.
  if (absl::StatusOr<PgResult> r = (*pg)->Exec(
          "LOCK TABLE gyros, model_versions, aliases, alias_history "
          "IN SHARE ROW EXCLUSIVE MODE",
          "migrate");
      !r.ok()) {
    return r.status();
  }
  absl::StatusOr<PgResult> existing =
      (*pg)->RunSql("SELECT count(*) FROM gyros", PgParams(), "migrate");
  if (!existing.ok()) return existing.status();
  if (existing->Int64(0, 0) != 0) {
    return absl::FailedPreconditionError(absl::StrCat(
        "the target registry already holds ", existing->Int64(0, 0),
        " gyros; migrate into an empty registry"));
  }

  MigrationReport report;
  absl::Status copied =
      registry_internal::GuardSqlite("read source", [&]() -> absl::Status {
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
  if (absl::StatusOr<PgResult> r = (*pg)->Exec(
          "SELECT setval(pg_get_serial_sequence('alias_history', 'id'), "
          "COALESCE(MAX(id), 0) + 1, false) FROM alias_history",
          "migrate");
      !r.ok()) {
    return r.status();
  }
  for (std::size_t i = 0; i < Tables().size(); ++i) {
    if (absl::Status s = ChecksumTarget(**pg, Tables()[i], &report.tables[i]);
        !s.ok()) {
      return s;
    }
  }
  if (absl::Status s = tx->Commit("migrate"); !s.ok()) return s;
  return report;
}

}  // namespace gyrocomp::registry_migrate
