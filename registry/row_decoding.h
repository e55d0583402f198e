#ifndef GYROCOMP_REGISTRY_ROW_DECODING_H_
#define GYROCOMP_REGISTRY_ROW_DECODING_H_

// The registry's rows as domain values, for both backends: the column lists
// of the version-info, alias-history and scale-factor-history SELECTs are
// the same on SQLite and PostgreSQL (sqlite_statements.h,
// postgres_statements.h), so one decoder per row kind serves both.
//
// `Row` reads column i of one result row:
//   std::string Bytes(int i) const;                  // byte-exact text/blob
//   std::int64_t Int64(int i) const;
//   std::optional<std::int64_t> OptionalInt64(int i) const;  // NULL: nullopt

#include <cstdint>
#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "registry/model_registry.h"
#include "registry/scale_factor_text.h"

namespace gyrocomp::registry_internal {

// serial, version, recipe, report_json, data_fingerprint, station, notes,
// parent_version, created_at (unix us), model_size_bytes.
template <typename Row>
ModelVersionInfo DecodeVersionInfo(const Row& row) {
  ModelVersionInfo info;
  info.serial = row.Bytes(0);
  info.version = row.Int64(1);
  info.recipe = row.Bytes(2);
  info.report_json = row.Bytes(3);
  info.data_fingerprint = row.Bytes(4);
  info.station = row.Bytes(5);
  info.notes = row.Bytes(6);
  info.parent_version = row.OptionalInt64(7);
  info.created_at = absl::FromUnixMicros(row.Int64(8));
  info.model_size_bytes = row.Int64(9);
  return info;
}

// id, serial, alias, from_version, to_version, actor, at (unix us).
template <typename Row>
AliasEvent DecodeAliasEvent(const Row& row) {
  AliasEvent event;
  event.id = row.Int64(0);
  event.serial = row.Bytes(1);
  event.alias = row.Bytes(2);
  event.from_version = row.OptionalInt64(3);
  event.to_version = row.OptionalInt64(4);
  event.actor = row.Bytes(5);
  event.at = absl::FromUnixMicros(row.Int64(6));
  return event;
}

// id, serial, from_scale_factor, to_scale_factor (scale_factor_text.h),
// actor, at (unix us). DATA_LOSS for a corrupt value.
template <typename Row>
absl::StatusOr<ScaleFactorEvent> DecodeScaleFactorEvent(const Row& row) {
  const std::string serial = row.Bytes(1);
  absl::StatusOr<std::optional<double>> from = DecodeScaleFactor(row.Bytes(2), serial);
  if (!from.ok()) return from.status();
  absl::StatusOr<std::optional<double>> to = DecodeScaleFactor(row.Bytes(3), serial);
  if (!to.ok()) return to.status();
  return ScaleFactorChange(row.Int64(0), serial, *from, *to, row.Bytes(4), row.Int64(5));
}

// id, serial, version, raised (0/1), peer, at (unix us), evidence.
template <typename Row>
StoredAlarm DecodeAlarm(const Row& row) {
  StoredAlarm alarm;
  alarm.id = row.Int64(0);
  alarm.serial = row.Bytes(1);
  alarm.version = row.Int64(2);
  alarm.raised = row.Int64(3) != 0;
  alarm.peer = row.Bytes(4);
  alarm.at = absl::FromUnixMicros(row.Int64(5));
  alarm.evidence = row.Bytes(6);
  return alarm;
}

}  // namespace gyrocomp::registry_internal

#endif  // GYROCOMP_REGISTRY_ROW_DECODING_H_
