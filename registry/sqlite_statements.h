#ifndef GYROCOMP_REGISTRY_SQLITE_STATEMENTS_H_
#define GYROCOMP_REGISTRY_SQLITE_STATEMENTS_H_

// Every SQL statement the registry runs, prepared once per connection and
// reused. SQL text is constant; every value is bound. Internal to the
// registry library.

#include "SQLiteCpp/Database.h"
#include "SQLiteCpp/Statement.h"
#include "absl/status/statusor.h"
#include "registry/model_registry.h"

namespace gyrocomp::registry_internal {

// Prepared statements of one connection. Parameters are ?1, ?2, ... in the
// order given in each comment. Not thread-safe: used only by the thread that
// holds the connection.
struct Statements {
  // Prepares all statements; throws SQLite::Exception (the schema must be
  // migrated first).
  explicit Statements(SQLite::Database& db);

  // (serial, created_at): creates the gyro row unless it exists.
  SQLite::Statement insert_gyro;
  // (serial) -> created_at.
  SQLite::Statement select_gyro;
  // (serial) -> next_version.
  SQLite::Statement select_next_version;
  // (serial): next_version += 1.
  SQLite::Statement bump_next_version;
  // (serial, version, recipe, report_json, data_fingerprint, station, notes,
  //  parent_version, created_at, size, model).
  SQLite::Statement insert_version;
  // (serial, version) -> info columns (see VersionInfoFromRow).
  SQLite::Statement select_version_info;
  // (serial, version) -> info columns, model.
  SQLite::Statement select_version_with_model;
  // (serial) -> MAX(version), NULL when the gyro has no versions.
  SQLite::Statement select_latest_version;
  // (serial, version).
  SQLite::Statement delete_version;
  // (after_serial, limit) -> serial, created_at, num_versions, latest.
  SQLite::Statement list_gyros;
  // (serial, before_version, limit) -> info columns, newest first.
  SQLite::Statement list_models;

  // (serial, alias) -> version.
  SQLite::Statement select_alias;
  // (serial, alias, version, updated_at): insert or move.
  SQLite::Statement upsert_alias;
  // (serial) -> alias, version, updated_at; by alias name.
  SQLite::Statement list_aliases;
  // (serial, version) -> alias; by alias name.
  SQLite::Statement aliases_of_version;
  // (serial, alias, from_version, to_version, actor, at).
  SQLite::Statement insert_history;
  // (serial) -> history columns (see AliasEventFromRow), oldest first.
  SQLite::Statement history_of_serial;
  // (serial, alias) -> history columns, oldest first.
  SQLite::Statement history_of_alias;

  // (serial) -> scale_factor text ('' for none); no row for no gyro.
  SQLite::Statement select_scale_factor;
  // (serial, scale_factor text).
  SQLite::Statement update_scale_factor;
  // (serial, from text, to text, actor, at).
  SQLite::Statement insert_scale_factor_history;
  // (serial) -> id, serial, from, to, actor, at; oldest first.
  SQLite::Statement scale_factor_history;

  // Shadow comparisons: the SQL of registry/shadow_comparison_rows.h.
  SQLite::Statement upsert_shadow_comparison;
  SQLite::Statement upsert_shadow_allan;
  SQLite::Statement select_shadow_comparisons;
  SQLite::Statement select_shadow_allan;

  // -> one row per problem, or the single row "ok".
  SQLite::Statement integrity_check;
  // -> table, rowid, parent table, fk index: one row per violation.
  SQLite::Statement foreign_key_check;
};

// Resets a statement and clears its bindings when the scope ends, so a
// statement never holds a read snapshot open or a pointer to freed bytes
// after use. Statements are used only through this.
class ScopedStatement {
 public:
  explicit ScopedStatement(SQLite::Statement& statement);
  ~ScopedStatement();
  ScopedStatement(const ScopedStatement&) = delete;
  ScopedStatement& operator=(const ScopedStatement&) = delete;

  SQLite::Statement* operator->() { return &statement_; }
  SQLite::Statement& operator*() { return statement_; }

 private:
  SQLite::Statement& statement_;
};

// Row decoders for the column lists above. The statement must be on a row.
ModelVersionInfo VersionInfoFromRow(const SQLite::Statement& row);
// The model column of select_version_with_model.
std::string ModelBytesFromRow(const SQLite::Statement& row);
AliasEvent AliasEventFromRow(const SQLite::Statement& row);
// A scale_factor_history row; DATA_LOSS for a corrupt value.
absl::StatusOr<ScaleFactorEvent> ScaleFactorEventFromRow(const SQLite::Statement& row);
// A drift_alarms row (id, serial, version, raised, peer, at, evidence).
StoredAlarm AlarmFromRow(const SQLite::Statement& row);

}  // namespace gyrocomp::registry_internal

#endif  // GYROCOMP_REGISTRY_SQLITE_STATEMENTS_H_
