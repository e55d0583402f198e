// PostgresRegistry's drift alarms: AppendAlarm, ListAlarms.

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "registry/postgres_registry_impl.h"
#include "registry/postgres_statements.h"
#include "registry/request_checks.h"

namespace gyrocomp::registry_internal {

absl::StatusOr<std::int64_t> PostgresRegistry::AppendAlarm(const StoredAlarm& alarm) {
  if (absl::Status s = ValidateAlarm(alarm); !s.ok()) return s;
  constexpr absl::string_view kWhat = "append alarm";
  std::vector<RegistryChange> made;
  return Write(kWhat, &made, [&](PgConnection& c) -> absl::StatusOr<std::int64_t> {
    if (absl::Status s = PgGyroExists(c, alarm.serial, kWhat); !s.ok()) return s;
    absl::StatusOr<PgResult> r = c.RunSql(
        "INSERT INTO drift_alarms (serial, version, raised, peer, at, evidence) "
        "VALUES ($1::text, $2::bigint, $3::bigint, $4::bytea, $5::bigint, $6::text) "
        "RETURNING id",
        PgParams()
            .Bytes(alarm.serial)
            .Int64(alarm.version)
            .Int64(alarm.raised ? 1 : 0)
            .Bytes(alarm.peer)
            .Int64(absl::ToUnixMicros(alarm.at))
            .Bytes(alarm.evidence),
        kWhat);
    if (!r.ok()) return r.status();
    return r->Int64(0, 0);
  });
}

absl::StatusOr<std::vector<StoredAlarm>> PostgresRegistry::ListAlarms(
    const std::string& serial_prefix, int limit) {
  if (absl::Status s = ValidateAlarmQuery(serial_prefix, limit); !s.ok()) return s;
  constexpr absl::string_view kWhat = "list alarms";
  return Read(kWhat, [&](PgConnection& c) -> absl::StatusOr<std::vector<StoredAlarm>> {
    absl::StatusOr<PgResult> r = c.RunSql(
        "SELECT id, serial, version, raised, peer, at, evidence FROM drift_alarms "
        "WHERE starts_with(serial, $1::text) ORDER BY id DESC LIMIT $2::bigint",
        PgParams().Bytes(serial_prefix).Int64(limit), kWhat);
    if (!r.ok()) return r.status();
    std::vector<StoredAlarm> out;
    for (int row = 0; row < r->rows(); ++row) out.push_back(pg::AlarmFromRow(*r, row));
    return out;
  });
}

}  // namespace gyrocomp::registry_internal
