// SqliteRegistry's drift alarms: AppendAlarm, ListAlarms.

#include <cstdint>
#include <string>
#include <vector>

#include "SQLiteCpp/Statement.h"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "registry/request_checks.h"
#include "registry/sqlite_registry_impl.h"
#include "registry/sqlite_statements.h"

namespace gyrocomp::registry_internal {

absl::StatusOr<std::int64_t> SqliteRegistry::AppendAlarm(const StoredAlarm& alarm) {
  if (absl::Status s = ValidateAlarm(alarm); !s.ok()) return s;
  return Write("append alarm", [&](Connection& c) -> absl::StatusOr<std::int64_t> {
    if (absl::Status s = GyroExists(c, alarm.serial); !s.ok()) return s;
    SQLite::Statement q(c.db(),
                        "INSERT INTO drift_alarms (serial, version, raised, peer, at, evidence) "
                        "VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
    q.bind(1, alarm.serial);
    q.bind(2, static_cast<std::int64_t>(alarm.version));
    q.bind(3, alarm.raised ? 1 : 0);
    q.bind(4, alarm.peer.data(), static_cast<int>(alarm.peer.size()));
    q.bind(5, static_cast<std::int64_t>(absl::ToUnixMicros(alarm.at)));
    q.bind(6, alarm.evidence);
    q.exec();
    return c.db().getLastInsertRowid();
  });
}

absl::StatusOr<std::vector<StoredAlarm>> SqliteRegistry::ListAlarms(
    const std::string& serial_prefix, int limit) {
  if (absl::Status s = ValidateAlarmQuery(serial_prefix, limit); !s.ok()) return s;
  return Read("list alarms", [&](Connection& c) -> absl::StatusOr<std::vector<StoredAlarm>> {
    SQLite::Statement q(c.db(),
                        "SELECT id, serial, version, raised, peer, at, evidence FROM drift_alarms "
                        "WHERE substr(serial, 1, length(?1)) = ?1 ORDER BY id DESC LIMIT ?2");
    q.bind(1, serial_prefix);
    q.bind(2, limit);
    std::vector<StoredAlarm> out;
    while (q.executeStep()) out.push_back(AlarmFromRow(q));
    return out;
  });
}

}  // namespace gyrocomp::registry_internal
