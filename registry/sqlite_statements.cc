#include "registry/sqlite_statements.h"

#include <optional>
#include <string>

#include "SQLiteCpp/Column.h"
#include "absl/strings/str_cat.h"
#include "registry/row_decoding.h"
#include "registry/shadow_comparison_rows.h"

namespace gyrocomp::registry_internal {
namespace {

// The ModelVersionInfo columns, in the order VersionInfoFromRow reads them.
constexpr char kInfoColumns[] =
    "serial, version, recipe, report_json, data_fingerprint, station, notes, "
    "parent_version, created_at, size";
constexpr int kModelColumn = 10;

constexpr char kHistoryColumns[] = "id, serial, alias, from_version, to_version, actor, at";

std::optional<std::int64_t> OptionalInt(const SQLite::Column& column) {
  if (column.isNull()) return std::nullopt;
  return column.getInt64();
}

// Byte-exact text or blob (embedded NULs included).
std::string Bytes(const SQLite::Column& column) {
  // sqlite3_column_blob before sqlite3_column_bytes, as SQLite recommends.
  const void* data = column.getBlob();
  const int size = column.getBytes();
  if (data == nullptr || size <= 0) return std::string();
  return std::string(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

// The current row of a statement, as row_decoding.h reads it.
struct SqliteRow {
  const SQLite::Statement& statement;
  std::string Bytes(int i) const { return registry_internal::Bytes(statement.getColumn(i)); }
  std::int64_t Int64(int i) const { return statement.getColumn(i).getInt64(); }
  std::optional<std::int64_t> OptionalInt64(int i) const {
    return OptionalInt(statement.getColumn(i));
  }
};

}  // namespace

Statements::Statements(SQLite::Database& db)
    : insert_gyro(db,
                  "INSERT INTO gyros (serial, created_at, next_version) "
                  "VALUES (?1, ?2, 1) ON CONFLICT (serial) DO NOTHING"),
      select_gyro(db, "SELECT created_at FROM gyros WHERE serial = ?1"),
      select_next_version(db, "SELECT next_version FROM gyros WHERE serial = ?1"),
      bump_next_version(db,
                        "UPDATE gyros SET next_version = next_version + 1 "
                        "WHERE serial = ?1"),
      insert_version(db, absl::StrCat("INSERT INTO model_versions (", kInfoColumns,
                                      ", model) VALUES (?1, ?2, ?3, ?4, ?5, ?6, "
                                      "?7, ?8, ?9, ?10, ?11)")),
      select_version_info(db, absl::StrCat("SELECT ", kInfoColumns,
                                           " FROM model_versions "
                                           "WHERE serial = ?1 AND version = ?2")),
      select_version_with_model(db, absl::StrCat("SELECT ", kInfoColumns,
                                                 ", model FROM model_versions "
                                                 "WHERE serial = ?1 AND version = ?2")),
      select_latest_version(db, "SELECT MAX(version) FROM model_versions WHERE serial = ?1"),
      delete_version(db, "DELETE FROM model_versions WHERE serial = ?1 AND version = ?2"),
      list_gyros(db,
                 "SELECT g.serial, g.created_at, COUNT(v.version), "
                 "COALESCE(MAX(v.version), 0) "
                 "FROM gyros AS g LEFT JOIN model_versions AS v "
                 "ON v.serial = g.serial "
                 "WHERE g.serial > ?1 GROUP BY g.serial ORDER BY g.serial "
                 "LIMIT ?2"),
      list_models(db, absl::StrCat("SELECT ", kInfoColumns,
                                   " FROM model_versions "
                                   "WHERE serial = ?1 AND version < ?2 "
                                   "ORDER BY version DESC LIMIT ?3")),
      select_alias(db,
                   "SELECT version FROM aliases "
                   "WHERE serial = ?1 AND alias = ?2"),
      upsert_alias(db,
                   "INSERT INTO aliases (serial, alias, version, updated_at) "
                   "VALUES (?1, ?2, ?3, ?4) ON CONFLICT (serial, alias) "
                   "DO UPDATE SET version = excluded.version, "
                   "updated_at = excluded.updated_at"),
      list_aliases(db,
                   "SELECT alias, version, updated_at FROM aliases "
                   "WHERE serial = ?1 ORDER BY alias"),
      aliases_of_version(db,
                         "SELECT alias FROM aliases "
                         "WHERE serial = ?1 AND version = ?2 ORDER BY alias"),
      insert_history(db,
                     "INSERT INTO alias_history "
                     "(serial, alias, from_version, to_version, actor, at) "
                     "VALUES (?1, ?2, ?3, ?4, ?5, ?6)"),
      history_of_serial(db, absl::StrCat("SELECT ", kHistoryColumns,
                                         " FROM alias_history "
                                         "WHERE serial = ?1 ORDER BY id")),
      history_of_alias(db, absl::StrCat("SELECT ", kHistoryColumns,
                                        " FROM alias_history "
                                        "WHERE serial = ?1 AND alias = ?2 "
                                        "ORDER BY id")),
      select_scale_factor(db, "SELECT scale_factor FROM gyros WHERE serial = ?1"),
      update_scale_factor(db, "UPDATE gyros SET scale_factor = ?2 WHERE serial = ?1"),
      insert_scale_factor_history(db,
                                  "INSERT INTO scale_factor_history "
                                  "(serial, from_scale_factor, to_scale_factor, actor, at) "
                                  "VALUES (?1, ?2, ?3, ?4, ?5)"),
      scale_factor_history(db,
                           "SELECT id, serial, from_scale_factor, to_scale_factor, actor, at "
                           "FROM scale_factor_history WHERE serial = ?1 ORDER BY id"),
      upsert_shadow_comparison(db, kUpsertShadowComparisonSql),
      upsert_shadow_allan(db, kUpsertShadowAllanSql),
      select_shadow_comparisons(db, kSelectShadowComparisonsSql),
      select_shadow_allan(db, kSelectShadowAllanSql),
      integrity_check(db, "PRAGMA integrity_check"),
      foreign_key_check(db, "PRAGMA foreign_key_check") {}

ScopedStatement::ScopedStatement(SQLite::Statement& statement) : statement_(statement) {}

ScopedStatement::~ScopedStatement() {
  statement_.tryReset();
  try {
    statement_.clearBindings();
  } catch (...) {
    // sqlite3_clear_bindings cannot fail on a valid statement; a destructor
    // never throws regardless.
  }
}

ModelVersionInfo VersionInfoFromRow(const SQLite::Statement& row) {
  return DecodeVersionInfo(SqliteRow{row});
}

std::string ModelBytesFromRow(const SQLite::Statement& row) {
  return Bytes(row.getColumn(kModelColumn));
}

AliasEvent AliasEventFromRow(const SQLite::Statement& row) {
  return DecodeAliasEvent(SqliteRow{row});
}

absl::StatusOr<ScaleFactorEvent> ScaleFactorEventFromRow(const SQLite::Statement& row) {
  return DecodeScaleFactorEvent(SqliteRow{row});
}

StoredAlarm AlarmFromRow(const SQLite::Statement& row) { return DecodeAlarm(SqliteRow{row}); }

}  // namespace gyrocomp::registry_internal
