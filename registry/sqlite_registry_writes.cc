// SqliteRegistry's writes: PutVersion, SetAlias, DeleteVersion.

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
#include "registry/request_checks.h"
#include "registry/sqlite_registry_impl.h"
#include "registry/sqlite_statements.h"

namespace gyrocomp::registry_internal {
namespace {

void BindOptional(SQLite::Statement& s, int index, std::optional<std::int64_t> value) {
  if (value.has_value()) {
    s.bind(index, *value);
  } else {
    s.bind(index);  // NULL
  }
}

// Inside a write transaction: points (serial, alias) at `version`, which
// exists, if the compare-and-set allows it, and appends the history row.
absl::StatusOr<AliasEvent> MoveAlias(Connection& c, const std::string& serial,
                                     const std::string& alias, std::int64_t version,
                                     std::optional<std::int64_t> expected, const std::string& actor,
                                     std::int64_t now_us) {
  Statements& s = c.statements();
  std::optional<std::int64_t> current;
  {
    ScopedStatement q(s.select_alias);
    q->bind(1, serial);
    q->bind(2, alias);
    if (q->executeStep()) current = q->getColumn(0).getInt64();
  }
  if (absl::Status st = CheckExpectedAlias(serial, alias, current, expected); !st.ok()) {
    return st;
  }
  {
    ScopedStatement q(s.upsert_alias);
    q->bind(1, serial);
    q->bind(2, alias);
    q->bind(3, version);
    q->bind(4, now_us);
    q->exec();
  }
  {
    ScopedStatement q(s.insert_history);
    q->bind(1, serial);
    q->bind(2, alias);
    BindOptional(*q, 3, current);
    q->bind(4, version);
    q->bind(5, actor);
    q->bind(6, now_us);
    q->exec();
  }
  return MoveEvent(c.db().getLastInsertRowid(), serial, alias, current, version, actor, now_us);
}

}  // namespace

absl::StatusOr<ModelVersionInfo> SqliteRegistry::PutVersion(const NewModelVersion& v) {
  if (absl::Status s = ValidateNewVersion(v); !s.ok()) return s;
  return Write("put version", [&](Connection& c) -> absl::StatusOr<ModelVersionInfo> {
    Statements& s = c.statements();
    const std::int64_t now_us = absl::ToUnixMicros(absl::Now());
    {
      ScopedStatement q(s.insert_gyro);
      q->bind(1, v.serial);
      q->bind(2, now_us);
      q->exec();
    }
    ModelVersionInfo info;
    {
      ScopedStatement q(s.select_next_version);
      q->bind(1, v.serial);
      if (!q->executeStep()) {
        return absl::InternalError(absl::StrCat("gyro \"", v.serial, "\" vanished during put"));
      }
      info.version = q->getColumn(0).getInt64();
    }
    {
      ScopedStatement q(s.bump_next_version);
      q->bind(1, v.serial);
      q->exec();
    }
    info = InfoOfNewVersion(v, info.version, now_us);
    {
      ScopedStatement q(s.insert_version);
      q->bind(1, info.serial);
      q->bind(2, info.version);
      q->bind(3, info.recipe);
      q->bind(4, info.report_json);
      q->bind(5, info.data_fingerprint);
      q->bind(6, info.station);
      q->bind(7, info.notes);
      BindOptional(*q, 8, info.parent_version);
      q->bind(9, now_us);
      q->bind(10, info.model_size_bytes);
      // No copy of the (large) model: the bytes outlive the statement use.
      q->bindNoCopy(11, v.model_bytes.data(), static_cast<int>(v.model_bytes.size()));
      q->exec();
    }
    if (v.set_scale_factor_hz_per_deg_per_h.has_value()) {
      absl::StatusOr<std::optional<ScaleFactorEvent>> changed =
          ChangeScaleFactor(c, v.serial, v.set_scale_factor_hz_per_deg_per_h, v.actor, now_us,
                            /*only_if_changed=*/true);
      if (!changed.ok()) return changed.status();
    }
    if (v.set_alias.has_value()) {
      absl::StatusOr<AliasEvent> moved =
          MoveAlias(c, v.serial, *v.set_alias, info.version, std::nullopt, v.actor, now_us);
      if (!moved.ok()) return moved.status();
    }
    return info;
  });
}

absl::StatusOr<AliasEvent> SqliteRegistry::SetAlias(const std::string& serial,
                                                    const std::string& alias, std::int64_t version,
                                                    std::optional<std::int64_t> expected_version,
                                                    const std::string& actor) {
  if (absl::Status s = ValidateSetAlias(serial, alias, version, expected_version); !s.ok()) {
    return s;
  }
  return Write("set alias", [&](Connection& c) -> absl::StatusOr<AliasEvent> {
    if (!VersionExists(c, serial, version)) {
      return VersionNotFound(c, serial, version);
    }
    return MoveAlias(c, serial, alias, version, expected_version, actor,
                     absl::ToUnixMicros(absl::Now()));
  });
}

absl::Status SqliteRegistry::DeleteVersion(const std::string& serial, std::int64_t version) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  if (absl::Status s = ValidateVersionNumber(version); !s.ok()) return s;
  return Write("delete version", [&](Connection& c) -> absl::Status {
    Statements& s = c.statements();
    if (!VersionExists(c, serial, version)) {
      return VersionNotFound(c, serial, version);
    }
    std::vector<std::string> aliases;
    {
      ScopedStatement q(s.aliases_of_version);
      q->bind(1, serial);
      q->bind(2, version);
      while (q->executeStep()) aliases.push_back(q->getColumn(0).getString());
    }
    if (!aliases.empty()) {
      return VersionIsAliased(serial, version, absl::StrJoin(aliases, ", "));
    }
    ScopedStatement q(s.delete_version);
    q->bind(1, serial);
    q->bind(2, version);
    q->exec();
    return absl::OkStatus();
  });
}

}  // namespace gyrocomp::registry_internal
