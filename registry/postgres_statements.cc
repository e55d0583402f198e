#include "registry/postgres_statements.h"

#include <cstdint>
#include <optional>
#include <string>

#include "registry/row_decoding.h"
#include "registry/shadow_comparison_rows.h"

namespace gyrocomp::registry_internal::pg {
namespace {

#define GYRO_INFO_COLUMNS                                                    \
  "serial, version, recipe, report_json, data_fingerprint, station, notes, " \
  "parent_version, created_at, size"
#define GYRO_HISTORY_COLUMNS "id, serial, alias, from_version, to_version, actor, at"

}  // namespace

const std::vector<PgStatement>& RegistryStatements() {
  static const auto* const statements = new std::vector<PgStatement>{
      {kInsertGyro,
       "INSERT INTO gyros (serial, created_at, next_version) "
       "VALUES ($1::text, $2::bigint, 1) ON CONFLICT (serial) DO NOTHING"},
      // Locks the gyro's row until commit: concurrent puts of one serial
      // (from any replica) queue here and each draws the next number.
      {kTakeNextVersion,
       "UPDATE gyros SET next_version = next_version + 1 "
       "WHERE serial = $1::text RETURNING next_version - 1"},
      // Serializes alias moves and deletes of one serial with its puts.
      {kLockGyro,
       "SELECT created_at FROM gyros WHERE serial = $1::text "
       "FOR UPDATE"},
      {kSelectGyro, "SELECT created_at FROM gyros WHERE serial = $1::text"},
      {kInsertVersion, "INSERT INTO model_versions (" GYRO_INFO_COLUMNS
                       ", model) VALUES ($1::text, $2::bigint, $3::bytea, $4::bytea, "
                       "$5::bytea, $6::bytea, $7::bytea, $8::bigint, $9::bigint, $10::bigint, "
                       "$11::bytea)"},
      {kSelectVersionInfo, "SELECT " GYRO_INFO_COLUMNS " FROM model_versions "
                           "WHERE serial = $1::text AND version = $2::bigint"},
      {kSelectVersionWithModel, "SELECT " GYRO_INFO_COLUMNS ", model FROM model_versions "
                                "WHERE serial = $1::text AND version = $2::bigint"},
      {kSelectLatestVersion, "SELECT MAX(version) FROM model_versions WHERE serial = $1::text"},
      {kDeleteVersion,
       "DELETE FROM model_versions "
       "WHERE serial = $1::text AND version = $2::bigint"},
      {kListGyros,
       "SELECT g.serial, g.created_at, COUNT(v.version), "
       "COALESCE(MAX(v.version), 0)::bigint "
       "FROM gyros AS g LEFT JOIN model_versions AS v "
       "ON v.serial = g.serial "
       "WHERE g.serial > $1::text GROUP BY g.serial ORDER BY g.serial "
       "LIMIT $2::bigint"},
      {kListModels, "SELECT " GYRO_INFO_COLUMNS " FROM model_versions "
                    "WHERE serial = $1::text AND version < $2::bigint "
                    "ORDER BY version DESC LIMIT $3::bigint"},
      {kSelectAlias,
       "SELECT version FROM aliases "
       "WHERE serial = $1::text AND alias = $2::text"},
      {kUpsertAlias,
       "INSERT INTO aliases (serial, alias, version, updated_at) "
       "VALUES ($1::text, $2::text, $3::bigint, $4::bigint) "
       "ON CONFLICT (serial, alias) DO UPDATE SET "
       "version = excluded.version, updated_at = excluded.updated_at"},
      {kListAliases,
       "SELECT alias, version, updated_at FROM aliases "
       "WHERE serial = $1::text ORDER BY alias"},
      {kAliasesOfVersion,
       "SELECT alias FROM aliases "
       "WHERE serial = $1::text AND version = $2::bigint ORDER BY alias"},
      {kInsertHistory,
       "INSERT INTO alias_history "
       "(serial, alias, from_version, to_version, actor, at) "
       "VALUES ($1::text, $2::text, $3::bigint, $4::bigint, $5::bytea, "
       "$6::bigint) RETURNING id"},
      {kHistoryOfSerial, "SELECT " GYRO_HISTORY_COLUMNS " FROM alias_history "
                         "WHERE serial = $1::text ORDER BY id"},
      {kHistoryOfAlias, "SELECT " GYRO_HISTORY_COLUMNS " FROM alias_history "
                        "WHERE serial = $1::text AND alias = $2::text ORDER BY id"},
      // Delivered to every listener when (and only if) the transaction
      // commits.
      {kNotify, "SELECT pg_notify('gyrocomp_registry', $1::text)"},
      // (serial) -> scale_factor text ('' for none). Writers lock the gyro
      // row first (kLockGyro) so that read and update do not interleave.
      {kSelectScaleFactor, "SELECT scale_factor FROM gyros WHERE serial = $1::text"},
      {kUpdateScaleFactor, "UPDATE gyros SET scale_factor = $2::text WHERE serial = $1::text"},
      {kInsertScaleFactorHistory,
       "INSERT INTO scale_factor_history "
       "(serial, from_scale_factor, to_scale_factor, actor, at) "
       "VALUES ($1::text, $2::text, $3::text, $4::bytea, $5::bigint) "
       "RETURNING id"},
      {kScaleFactorHistory,
       "SELECT id, serial, from_scale_factor, to_scale_factor, actor, at "
       "FROM scale_factor_history WHERE serial = $1::text ORDER BY id"},
      // registry/shadow_comparison_rows.h: the same SQL on both backends.
      {kUpsertShadowComparison, kUpsertShadowComparisonSql},
      {kUpsertShadowAllan, kUpsertShadowAllanSql},
      {kSelectShadowComparisons, kSelectShadowComparisonsSql},
      {kSelectShadowAllan, kSelectShadowAllanSql},
  };
  return *statements;
}

namespace {

// One row of a result, as row_decoding.h reads it.
struct PgRow {
  const PgResult& result;
  int row;
  std::string Bytes(int i) const { return result.Bytes(row, i); }
  std::int64_t Int64(int i) const { return result.Int64(row, i); }
  std::optional<std::int64_t> OptionalInt64(int i) const { return result.OptionalInt64(row, i); }
};

}  // namespace

ModelVersionInfo VersionInfoFromRow(const PgResult& r, int row) {
  return DecodeVersionInfo(PgRow{r, row});
}

AliasEvent AliasEventFromRow(const PgResult& r, int row) { return DecodeAliasEvent(PgRow{r, row}); }

absl::StatusOr<ScaleFactorEvent> ScaleFactorEventFromRow(const PgResult& r, int row) {
  return DecodeScaleFactorEvent(PgRow{r, row});
}

StoredAlarm AlarmFromRow(const PgResult& r, int row) { return DecodeAlarm(PgRow{r, row}); }

}  // namespace gyrocomp::registry_internal::pg
