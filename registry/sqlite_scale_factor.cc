// SqliteRegistry's scale factor: SetScaleFactor, GetScaleFactor,
// ScaleFactorHistory.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "registry/scale_factor_text.h"
#include "registry/sqlite_registry_impl.h"
#include "registry/sqlite_statements.h"

namespace gyrocomp::registry_internal {
namespace {

absl::StatusOr<std::optional<double>> ReadScaleFactor(Connection& c, const std::string& serial) {
  ScopedStatement q(c.statements().select_scale_factor);
  q->bind(1, serial);
  if (!q->executeStep()) return NoSuchGyro(serial);
  return DecodeScaleFactor(q->getColumn(0).getString(), serial);
}

}  // namespace

absl::StatusOr<std::optional<ScaleFactorEvent>> ChangeScaleFactor(
    Connection& c, const std::string& serial, std::optional<double> to, const std::string& actor,
    std::int64_t now_us, bool only_if_changed) {
  absl::StatusOr<std::optional<double>> from = ReadScaleFactor(c, serial);
  if (!from.ok()) return from.status();
  if (only_if_changed && *from == to) {
    return std::optional<ScaleFactorEvent>();
  }
  Statements& s = c.statements();
  const std::string to_text = EncodeScaleFactor(to);
  const std::string from_text = EncodeScaleFactor(*from);
  {
    ScopedStatement q(s.update_scale_factor);
    q->bind(1, serial);
    q->bind(2, to_text);
    q->exec();
  }
  {
    ScopedStatement q(s.insert_scale_factor_history);
    q->bind(1, serial);
    q->bind(2, from_text);
    q->bind(3, to_text);
    q->bind(4, actor);
    q->bind(5, now_us);
    q->exec();
  }
  return std::optional<ScaleFactorEvent>(
      ScaleFactorChange(c.db().getLastInsertRowid(), serial, *from, to, actor, now_us));
}

absl::StatusOr<ScaleFactorEvent> SqliteRegistry::SetScaleFactor(
    const std::string& serial, std::optional<double> hz_per_deg_per_h, const std::string& actor) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  if (absl::Status s = ValidateScaleFactor(hz_per_deg_per_h); !s.ok()) return s;
  return Write("set scale factor", [&](Connection& c) -> absl::StatusOr<ScaleFactorEvent> {
    absl::StatusOr<std::optional<ScaleFactorEvent>> event =
        ChangeScaleFactor(c, serial, hz_per_deg_per_h, actor, absl::ToUnixMicros(absl::Now()),
                          /*only_if_changed=*/false);
    if (!event.ok()) return event.status();
    return **event;
  });
}

absl::StatusOr<std::optional<double>> SqliteRegistry::GetScaleFactor(const std::string& serial) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  return Read("get scale factor", [&](Connection& c) { return ReadScaleFactor(c, serial); });
}

absl::StatusOr<std::vector<ScaleFactorEvent>> SqliteRegistry::ScaleFactorHistory(
    const std::string& serial) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  return Read("scale factor history",
              [&](Connection& c) -> absl::StatusOr<std::vector<ScaleFactorEvent>> {
                if (absl::Status s = GyroExists(c, serial); !s.ok()) return s;
                std::vector<ScaleFactorEvent> events;
                ScopedStatement q(c.statements().scale_factor_history);
                q->bind(1, serial);
                while (q->executeStep()) {
                  absl::StatusOr<ScaleFactorEvent> e = ScaleFactorEventFromRow(*q);
                  if (!e.ok()) return e.status();
                  events.push_back(*std::move(e));
                }
                return events;
              });
}

}  // namespace gyrocomp::registry_internal
