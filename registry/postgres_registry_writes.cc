// PostgresRegistry's writes: PutVersion, SetAlias, DeleteVersion.
// (SetScaleFactor is in postgres_scale_factor.cc.)

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "registry/postgres_registry_impl.h"
#include "registry/postgres_statements.h"
#include "registry/request_checks.h"

namespace gyrocomp::registry_internal {
namespace {

// Queues `change` for delivery to every listener at commit, and appends it
// to `made` for this instance's own watcher.
absl::Status Notify(PgConnection& c, const RegistryChange& change,
                    std::vector<RegistryChange>* made, absl::string_view what) {
  const std::string payload = EncodeRegistryChange(change);
  if (absl::Status s = c.Run(pg::kNotify, PgParams().Bytes(payload), what).status(); !s.ok()) {
    return s;
  }
  made->push_back(change);
  return absl::OkStatus();
}

// Inside a write transaction that holds the gyro's row lock: points
// (serial, alias) at `version`, which exists, if the compare-and-set allows
// it, appends the history row and queues the notification.
absl::StatusOr<AliasEvent> MoveAlias(PgConnection& c, const std::string& serial,
                                     const std::string& alias, std::int64_t version,
                                     std::optional<std::int64_t> expected, const std::string& actor,
                                     std::int64_t now_us, std::vector<RegistryChange>* made,
                                     absl::string_view what) {
  absl::StatusOr<PgResult> row =
      c.Run(pg::kSelectAlias, PgParams().Bytes(serial).Bytes(alias), what);
  if (!row.ok()) return row.status();
  std::optional<std::int64_t> current;
  if (row->rows() > 0) current = row->Int64(0, 0);
  if (absl::Status s = CheckExpectedAlias(serial, alias, current, expected); !s.ok()) {
    return s;
  }
  if (absl::StatusOr<PgResult> up =
          c.Run(pg::kUpsertAlias,
                PgParams().Bytes(serial).Bytes(alias).Int64(version).Int64(now_us), what);
      !up.ok()) {
    return up.status();
  }
  absl::StatusOr<PgResult> history = c.Run(pg::kInsertHistory,
                                           PgParams()
                                               .Bytes(serial)
                                               .Bytes(alias)
                                               .OptionalInt64(current)
                                               .Int64(version)
                                               .Bytes(actor)
                                               .Int64(now_us),
                                           what);
  if (!history.ok()) return history.status();
  RegistryChange change{RegistryChange::Kind::kAliasMoved, serial, alias, version};
  if (absl::Status s = Notify(c, change, made, what); !s.ok()) return s;
  return MoveEvent(history->Int64(0, 0), serial, alias, current, version, actor, now_us);
}

}  // namespace

absl::Status LockGyro(PgConnection& c, const std::string& serial, absl::string_view what) {
  absl::StatusOr<PgResult> locked = c.Run(pg::kLockGyro, PgParams().Bytes(serial), what);
  if (!locked.ok()) return locked.status();
  if (locked->rows() == 0) return NoSuchGyro(serial);
  return absl::OkStatus();
}

absl::StatusOr<ModelVersionInfo> PostgresRegistry::PutVersion(const NewModelVersion& v) {
  if (absl::Status s = ValidateNewVersion(v); !s.ok()) return s;
  constexpr absl::string_view kWhat = "put version";
  std::vector<RegistryChange> made;
  return Write(kWhat, &made, [&](PgConnection& c) -> absl::StatusOr<ModelVersionInfo> {
    const std::int64_t now_us = absl::ToUnixMicros(absl::Now());
    if (absl::StatusOr<PgResult> r =
            c.Run(pg::kInsertGyro, PgParams().Bytes(v.serial).Int64(now_us), kWhat);
        !r.ok()) {
      return r.status();
    }
    absl::StatusOr<PgResult> next = c.Run(pg::kTakeNextVersion, PgParams().Bytes(v.serial), kWhat);
    if (!next.ok()) return next.status();
    if (next->rows() != 1) {
      return absl::InternalError(absl::StrCat("gyro \"", v.serial, "\" vanished during put"));
    }
    const ModelVersionInfo info = InfoOfNewVersion(v, next->Int64(0, 0), now_us);
    if (absl::StatusOr<PgResult> r = c.Run(pg::kInsertVersion,
                                           PgParams()
                                               .Bytes(info.serial)
                                               .Int64(info.version)
                                               .Bytes(info.recipe)
                                               .Bytes(info.report_json)
                                               .Bytes(info.data_fingerprint)
                                               .Bytes(info.station)
                                               .Bytes(info.notes)
                                               .OptionalInt64(info.parent_version)
                                               .Int64(now_us)
                                               .Int64(info.model_size_bytes)
                                               .Bytes(v.model_bytes),
                                           kWhat);
        !r.ok()) {
      return r.status();
    }
    RegistryChange added{RegistryChange::Kind::kVersionAdded, v.serial, "", info.version};
    if (absl::Status s = Notify(c, added, &made, kWhat); !s.ok()) return s;
    if (v.set_scale_factor_hz_per_deg_per_h.has_value()) {
      absl::StatusOr<std::optional<ScaleFactorEvent>> changed =
          PgChangeScaleFactor(c, v.serial, v.set_scale_factor_hz_per_deg_per_h, v.actor, now_us,
                              /*only_if_changed=*/true, kWhat);
      if (!changed.ok()) return changed.status();
    }
    if (v.set_alias.has_value()) {
      absl::StatusOr<AliasEvent> moved = MoveAlias(c, v.serial, *v.set_alias, info.version,
                                                   std::nullopt, v.actor, now_us, &made, kWhat);
      if (!moved.ok()) return moved.status();
    }
    return info;
  });
}

absl::StatusOr<AliasEvent> PostgresRegistry::SetAlias(const std::string& serial,
                                                      const std::string& alias,
                                                      std::int64_t version,
                                                      std::optional<std::int64_t> expected_version,
                                                      const std::string& actor) {
  if (absl::Status s = ValidateSetAlias(serial, alias, version, expected_version); !s.ok()) {
    return s;
  }
  constexpr absl::string_view kWhat = "set alias";
  std::vector<RegistryChange> made;
  return Write(kWhat, &made, [&](PgConnection& c) -> absl::StatusOr<AliasEvent> {
    if (absl::Status s = LockGyro(c, serial, kWhat); !s.ok()) return s;
    if (absl::Status s = PgVersionExists(c, serial, version, kWhat); !s.ok()) {
      return s;
    }
    return MoveAlias(c, serial, alias, version, expected_version, actor,
                     absl::ToUnixMicros(absl::Now()), &made, kWhat);
  });
}

absl::Status PostgresRegistry::DeleteVersion(const std::string& serial, std::int64_t version) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  if (absl::Status s = ValidateVersionNumber(version); !s.ok()) return s;
  constexpr absl::string_view kWhat = "delete version";
  std::vector<RegistryChange> made;
  return Write(kWhat, &made, [&](PgConnection& c) -> absl::Status {
    if (absl::Status s = LockGyro(c, serial, kWhat); !s.ok()) return s;
    if (absl::Status s = PgVersionExists(c, serial, version, kWhat); !s.ok()) {
      return s;
    }
    absl::StatusOr<PgResult> aliased =
        c.Run(pg::kAliasesOfVersion, PgParams().Bytes(serial).Int64(version), kWhat);
    if (!aliased.ok()) return aliased.status();
    if (aliased->rows() > 0) {
      std::vector<std::string> aliases;
      for (int row = 0; row < aliased->rows(); ++row) {
        aliases.push_back(aliased->Bytes(row, 0));
      }
      return VersionIsAliased(serial, version, absl::StrJoin(aliases, ", "));
    }
    if (absl::StatusOr<PgResult> r =
            c.Run(pg::kDeleteVersion, PgParams().Bytes(serial).Int64(version), kWhat);
        !r.ok()) {
      return r.status();
    }
    RegistryChange deleted{RegistryChange::Kind::kVersionDeleted, serial, "", version};
    return Notify(c, deleted, &made, kWhat);
  });
}

}  // namespace gyrocomp::registry_internal
