#ifndef GYROCOMP_REGISTRY_POSTGRES_STATEMENTS_H_
#define GYROCOMP_REGISTRY_POSTGRES_STATEMENTS_H_

// The registry's SQL for PostgreSQL: named statements prepared once per
// connection, and the row readers that go with them. Internal to the
// registry library.

#include <vector>

#include "absl/status/statusor.h"
#include "registry/model_registry.h"
#include "registry/postgres_connection.h"

namespace gyrocomp::registry_internal::pg {

// Statement names (see postgres_statements.cc for their SQL and parameters).
inline constexpr char kInsertGyro[] = "insert_gyro";
inline constexpr char kTakeNextVersion[] = "take_next_version";
inline constexpr char kLockGyro[] = "lock_gyro";
inline constexpr char kSelectGyro[] = "select_gyro";
inline constexpr char kInsertVersion[] = "insert_version";
inline constexpr char kSelectVersionInfo[] = "select_version_info";
inline constexpr char kSelectVersionWithModel[] = "select_version_with_model";
inline constexpr char kSelectLatestVersion[] = "select_latest_version";
inline constexpr char kDeleteVersion[] = "delete_version";
inline constexpr char kListGyros[] = "list_gyros";
inline constexpr char kListModels[] = "list_models";
inline constexpr char kSelectAlias[] = "select_alias";
inline constexpr char kUpsertAlias[] = "upsert_alias";
inline constexpr char kListAliases[] = "list_aliases";
inline constexpr char kAliasesOfVersion[] = "aliases_of_version";
inline constexpr char kInsertHistory[] = "insert_history";
inline constexpr char kHistoryOfSerial[] = "history_of_serial";
inline constexpr char kHistoryOfAlias[] = "history_of_alias";
inline constexpr char kNotify[] = "notify";
inline constexpr char kSelectScaleFactor[] = "select_scale_factor";
inline constexpr char kUpdateScaleFactor[] = "update_scale_factor";
inline constexpr char kInsertScaleFactorHistory[] = "insert_scale_factor_history";
inline constexpr char kScaleFactorHistory[] = "scale_factor_history";
inline constexpr char kUpsertShadowComparison[] = "upsert_shadow_comparison";
inline constexpr char kUpsertShadowAllan[] = "upsert_shadow_allan";
inline constexpr char kSelectShadowComparisons[] = "select_shadow_comparisons";
inline constexpr char kSelectShadowAllan[] = "select_shadow_allan";

// Every statement above.
const std::vector<PgStatement>& RegistryStatements();

// Rows of select_version_info / list_models (and the first ten columns of
// select_version_with_model), whose 11th column is the model.
ModelVersionInfo VersionInfoFromRow(const PgResult& result, int row);
inline constexpr int kModelColumn = 10;
// Rows of history_of_serial / history_of_alias.
AliasEvent AliasEventFromRow(const PgResult& result, int row);
// Rows of scale_factor_history; DATA_LOSS for a corrupt value.
absl::StatusOr<ScaleFactorEvent> ScaleFactorEventFromRow(const PgResult& result, int row);
// A drift_alarms row (id, serial, version, raised, peer, at, evidence).
StoredAlarm AlarmFromRow(const PgResult& result, int row);

}  // namespace gyrocomp::registry_internal::pg

#endif  // GYROCOMP_REGISTRY_POSTGRES_STATEMENTS_H_
