// PostgresRegistry's scale factor: SetScaleFactor, GetScaleFactor,
// ScaleFactorHistory.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "registry/postgres_registry_impl.h"
#include "registry/postgres_statements.h"
#include "registry/request_checks.h"
#include "registry/scale_factor_text.h"

namespace gyrocomp::registry_internal {
namespace {

absl::StatusOr<std::optional<double>> PgReadScaleFactor(PgConnection& c, const std::string& serial,
                                                        absl::string_view what) {
  absl::StatusOr<PgResult> row = c.Run(pg::kSelectScaleFactor, PgParams().Bytes(serial), what);
  if (!row.ok()) return row.status();
  if (row->rows() == 0) return NoSuchGyro(serial);
  return DecodeScaleFactor(row->Bytes(0, 0), serial);
}

}  // namespace

absl::StatusOr<std::optional<ScaleFactorEvent>> PgChangeScaleFactor(
    PgConnection& c, const std::string& serial, std::optional<double> to, const std::string& actor,
    std::int64_t now_us, bool only_if_changed, absl::string_view what) {
  absl::StatusOr<std::optional<double>> from = PgReadScaleFactor(c, serial, what);
  if (!from.ok()) return from.status();
  if (only_if_changed && *from == to) {
    return std::optional<ScaleFactorEvent>();
  }
  const std::string to_text = EncodeScaleFactor(to);
  const std::string from_text = EncodeScaleFactor(*from);
  if (absl::StatusOr<PgResult> r =
          c.Run(pg::kUpdateScaleFactor, PgParams().Bytes(serial).Bytes(to_text), what);
      !r.ok()) {
    return r.status();
  }
  absl::StatusOr<PgResult> history = c.Run(
      pg::kInsertScaleFactorHistory,
      PgParams().Bytes(serial).Bytes(from_text).Bytes(to_text).Bytes(actor).Int64(now_us), what);
  if (!history.ok()) return history.status();
  return std::optional<ScaleFactorEvent>(
      ScaleFactorChange(history->Int64(0, 0), serial, *from, to, actor, now_us));
}

absl::StatusOr<ScaleFactorEvent> PostgresRegistry::SetScaleFactor(
    const std::string& serial, std::optional<double> hz_per_deg_per_h, const std::string& actor) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  if (absl::Status s = ValidateScaleFactor(hz_per_deg_per_h); !s.ok()) return s;
  constexpr absl::string_view kWhat = "set scale factor";
  std::vector<RegistryChange> made;
  return Write(kWhat, &made, [&](PgConnection& c) -> absl::StatusOr<ScaleFactorEvent> {
    if (absl::Status s = LockGyro(c, serial, kWhat); !s.ok()) {
      return s;
    }
    absl::StatusOr<std::optional<ScaleFactorEvent>> event =
        PgChangeScaleFactor(c, serial, hz_per_deg_per_h, actor, absl::ToUnixMicros(absl::Now()),
                            /*only_if_changed=*/false, kWhat);
    if (!event.ok()) return event.status();
    return **event;
  });
}

absl::StatusOr<std::optional<double>> PostgresRegistry::GetScaleFactor(const std::string& serial) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  constexpr absl::string_view kWhat = "get scale factor";
  return Read(kWhat, [&](PgConnection& c) { return PgReadScaleFactor(c, serial, kWhat); });
}

absl::StatusOr<std::vector<ScaleFactorEvent>> PostgresRegistry::ScaleFactorHistory(
    const std::string& serial) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  constexpr absl::string_view kWhat = "scale factor history";
  return Read(kWhat, [&](PgConnection& c) -> absl::StatusOr<std::vector<ScaleFactorEvent>> {
    if (absl::Status s = PgGyroExists(c, serial, kWhat); !s.ok()) return s;
    absl::StatusOr<PgResult> rows = c.Run(pg::kScaleFactorHistory, PgParams().Bytes(serial), kWhat);
    if (!rows.ok()) return rows.status();
    std::vector<ScaleFactorEvent> events;
    for (int row = 0; row < rows->rows(); ++row) {
      absl::StatusOr<ScaleFactorEvent> e = pg::ScaleFactorEventFromRow(*rows, row);
      if (!e.ok()) return e.status();
      events.push_back(*std::move(e));
    }
    return events;
  });
}

}  // namespace gyrocomp::registry_internal
