#include "registry/sqlite_schema.h"

#include <cstdint>
#include <iterator>
#include <string>

#include "SQLiteCpp/Statement.h"
#include "SQLiteCpp/Transaction.h"
#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "registry/schema_migration.h"
#include "registry/sqlite_error.h"

namespace gyrocomp::registry_internal {
namespace {

// SchemaMigration steps, append-only (registry/schema_migration.h).
constexpr SchemaMigration kMigrations[] = {
    {1, R"sql(
CREATE TABLE gyros (
  serial        TEXT    NOT NULL PRIMARY KEY,
  created_at    INTEGER NOT NULL,
  next_version  INTEGER NOT NULL DEFAULT 1 CHECK (next_version >= 1)
);
CREATE TABLE model_versions (
  serial            TEXT    NOT NULL REFERENCES gyros (serial),
  version           INTEGER NOT NULL CHECK (version >= 1),
  recipe            TEXT    NOT NULL,
  report_json       TEXT    NOT NULL,
  data_fingerprint  TEXT    NOT NULL,
  station           TEXT    NOT NULL,
  notes             TEXT    NOT NULL,
  parent_version    INTEGER CHECK (parent_version IS NULL OR parent_version >= 1),
  created_at        INTEGER NOT NULL,
  size              INTEGER NOT NULL CHECK (size >= 0),
  model             BLOB    NOT NULL,
  UNIQUE (serial, version)
);
CREATE TABLE aliases (
  serial      TEXT    NOT NULL,
  alias       TEXT    NOT NULL,
  version     INTEGER NOT NULL,
  updated_at  INTEGER NOT NULL,
  PRIMARY KEY (serial, alias),
  FOREIGN KEY (serial, version) REFERENCES model_versions (serial, version)
) WITHOUT ROWID;
-- Lets a model_versions delete find referencing aliases without a scan.
CREATE INDEX aliases_by_version ON aliases (serial, version);
CREATE TABLE alias_history (
  id            INTEGER PRIMARY KEY AUTOINCREMENT,
  serial        TEXT    NOT NULL REFERENCES gyros (serial),
  alias         TEXT    NOT NULL,
  from_version  INTEGER,
  to_version    INTEGER,
  actor         TEXT    NOT NULL,
  at            INTEGER NOT NULL
);
CREATE INDEX alias_history_by_alias ON alias_history (serial, alias, id);
)sql"},
    // The gyro's scale factor (Hz per deg/h) as decimal text, '' for none
    // (registry/scale_factor_text.h), and its audit history.
    {2, R"sql(
ALTER TABLE gyros ADD COLUMN scale_factor TEXT NOT NULL DEFAULT '';
CREATE TABLE scale_factor_history (
  id      INTEGER PRIMARY KEY AUTOINCREMENT,
  serial  TEXT    NOT NULL REFERENCES gyros (serial),
  from_scale_factor  TEXT NOT NULL,
  to_scale_factor    TEXT NOT NULL,
  actor   TEXT    NOT NULL,
  at      INTEGER NOT NULL
);
CREATE INDEX scale_factor_history_by_serial
  ON scale_factor_history (serial, id);
)sql"},
    // Shadow comparisons' additive sums (registry/shadow_comparison_rows.h).
    {3, R"sql(
CREATE TABLE shadow_comparisons (
  serial           TEXT    NOT NULL REFERENCES gyros (serial),
  primary_version  INTEGER NOT NULL CHECK (primary_version >= 1),
  shadow_version   INTEGER NOT NULL CHECK (shadow_version >= 1),
  sample_period_s  REAL    NOT NULL,
  samples          INTEGER NOT NULL,
  primary_sum      REAL    NOT NULL,
  primary_sum_sq   REAL    NOT NULL,
  primary_flagged  INTEGER NOT NULL,
  shadow_sum       REAL    NOT NULL,
  shadow_sum_sq    REAL    NOT NULL,
  shadow_flagged   INTEGER NOT NULL,
  updated_at       INTEGER NOT NULL,
  PRIMARY KEY (serial, primary_version, shadow_version)
) WITHOUT ROWID;
CREATE TABLE shadow_comparison_allan (
  serial               TEXT    NOT NULL,
  primary_version      INTEGER NOT NULL,
  shadow_version       INTEGER NOT NULL,
  octave               INTEGER NOT NULL CHECK (octave >= 0),
  num_diffs            INTEGER NOT NULL,
  primary_sum_sq_diff  REAL    NOT NULL,
  shadow_sum_sq_diff   REAL    NOT NULL,
  PRIMARY KEY (serial, primary_version, shadow_version, octave),
  FOREIGN KEY (serial, primary_version, shadow_version)
    REFERENCES shadow_comparisons (serial, primary_version, shadow_version)
) WITHOUT ROWID;
)sql"},
    // Drift alarms of Compensate streams with their evidence
    // (registry/model_registry.h StoredAlarm).
    {4, R"sql(
CREATE TABLE drift_alarms (
  id        INTEGER PRIMARY KEY AUTOINCREMENT,
  serial    TEXT    NOT NULL REFERENCES gyros (serial),
  version   INTEGER NOT NULL CHECK (version >= 1),
  raised    INTEGER NOT NULL CHECK (raised IN (0, 1)),
  peer      BLOB    NOT NULL,
  at        INTEGER NOT NULL,
  evidence  TEXT    NOT NULL
);
CREATE INDEX drift_alarms_by_serial ON drift_alarms (serial, id);
)sql"},
};
static_assert(std::size(kMigrations) == kSchemaVersion,
              "kSchemaVersion must equal the number of migration steps");

struct FileIdentity {
  std::int32_t application_id = 0;
  int user_version = 0;
  int num_schema_objects = 0;
};

FileIdentity ReadIdentity(SQLite::Database& db) {
  FileIdentity id;
  id.application_id = db.execAndGet("PRAGMA application_id").getInt();
  id.user_version = db.execAndGet("PRAGMA user_version").getInt();
  id.num_schema_objects = db.execAndGet("SELECT count(*) FROM sqlite_master").getInt();
  return id;
}

// OK when this build may use (and migrate) the file.
absl::Status CheckIdentity(const FileIdentity& id, const std::string& path) {
  const bool empty_file =
      id.application_id == 0 && id.user_version == 0 && id.num_schema_objects == 0;
  if (empty_file) return absl::OkStatus();
  if (id.application_id != kApplicationId) {
    return absl::FailedPreconditionError(
        absl::StrFormat("%s is not a gyrocomp registry: application_id is 0x%08X, expected "
                        "0x%08X",
                        path, static_cast<std::uint32_t>(id.application_id),
                        static_cast<std::uint32_t>(kApplicationId)));
  }
  if (id.user_version > kSchemaVersion) {
    return absl::FailedPreconditionError(absl::StrCat(
        path, " has registry schema version ", id.user_version, "; this build knows up to ",
        kSchemaVersion, ". Upgrade gyrocomp to open it."));
  }
  if (id.user_version < 0) {
    return absl::FailedPreconditionError(
        absl::StrCat(path, " has an invalid schema version ", id.user_version));
  }
  return absl::OkStatus();
}

absl::Status EnableWal(SQLite::Database& db, const std::string& path) {
  SQLite::Statement pragma(db, "PRAGMA journal_mode = WAL");
  if (!pragma.executeStep()) {
    return absl::InternalError(absl::StrCat(path, ": PRAGMA journal_mode returned nothing"));
  }
  const std::string mode = pragma.getColumn(0).getString();
  if (mode != "wal") {
    return absl::InternalError(
        absl::StrCat(path, ": cannot enable WAL journaling (journal_mode is ", mode, ")"));
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status CheckAndMigrate(SQLite::Database& db, const std::string& path) {
  return GuardSqlite(absl::StrCat("open registry ", path), [&]() -> absl::Status {
    // Read-only look first: a foreign file is refused before it is touched.
    if (absl::Status s = CheckIdentity(ReadIdentity(db), path); !s.ok()) {
      return s;
    }
    if (absl::Status s = EnableWal(db, path); !s.ok()) return s;

    SQLite::Transaction tx(db, SQLite::TransactionBehavior::IMMEDIATE);
    // Another process may have created or migrated the file meanwhile.
    const FileIdentity id = ReadIdentity(db);
    if (absl::Status s = CheckIdentity(id, path); !s.ok()) return s;
    if (id.application_id == 0) {
      db.exec(absl::StrCat("PRAGMA application_id = ", kApplicationId));
    }
    for (const SchemaMigration& step : kMigrations) {
      if (step.to_version <= id.user_version) continue;
      db.exec(step.sql);
      // Constant text: the number comes from the table above.
      db.exec(absl::StrCat("PRAGMA user_version = ", step.to_version));
    }
    tx.commit();
    return absl::OkStatus();
  });
}

}  // namespace gyrocomp::registry_internal
