// PostgresRegistry's reads: GetVersion, Resolve, listings, history,
// integrity, size.

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/time/time.h"
#include "registry/page_token.h"
#include "registry/postgres_registry_impl.h"
#include "registry/postgres_statements.h"
#include "registry/request_checks.h"

namespace gyrocomp::registry_internal {

absl::Status PgGyroExists(PgConnection& c, const std::string& serial, absl::string_view what) {
  absl::StatusOr<PgResult> r = c.Run(pg::kSelectGyro, PgParams().Bytes(serial), what);
  if (!r.ok()) return r.status();
  return r->rows() > 0 ? absl::OkStatus() : NoSuchGyro(serial);
}

absl::Status PgVersionExists(PgConnection& c, const std::string& serial, std::int64_t version,
                             absl::string_view what) {
  absl::StatusOr<PgResult> r =
      c.Run(pg::kSelectVersionInfo, PgParams().Bytes(serial).Int64(version), what);
  if (!r.ok()) return r.status();
  if (r->rows() > 0) return absl::OkStatus();
  if (absl::Status s = PgGyroExists(c, serial, what); !s.ok()) return s;
  return NoSuchVersion(serial, version);
}

absl::StatusOr<StoredModel> PostgresRegistry::GetVersion(const std::string& serial,
                                                         std::int64_t version, bool include_model) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  if (absl::Status s = ValidateVersionNumber(version); !s.ok()) return s;
  constexpr absl::string_view kWhat = "get version";
  return Read(kWhat, [&](PgConnection& c) -> absl::StatusOr<StoredModel> {
    absl::StatusOr<PgResult> r =
        c.Run(include_model ? pg::kSelectVersionWithModel : pg::kSelectVersionInfo,
              PgParams().Bytes(serial).Int64(version), kWhat);
    if (!r.ok()) return r.status();
    if (r->rows() == 0) {
      if (absl::Status s = PgGyroExists(c, serial, kWhat); !s.ok()) return s;
      return NoSuchVersion(serial, version);
    }
    StoredModel stored;
    stored.info = pg::VersionInfoFromRow(*r, 0);
    if (include_model) stored.model_bytes = r->Bytes(0, pg::kModelColumn);
    return stored;
  });
}

absl::StatusOr<std::int64_t> PostgresRegistry::Resolve(const std::string& serial,
                                                       const std::string& selector) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  absl::StatusOr<Selector> parsed = ParseSelector(selector);
  if (!parsed.ok()) return parsed.status();
  constexpr absl::string_view kWhat = "resolve";
  return Read(kWhat, [&](PgConnection& c) -> absl::StatusOr<std::int64_t> {
    switch (parsed->kind) {
      case Selector::Kind::kNumber:
        if (absl::Status s = PgVersionExists(c, serial, parsed->number, kWhat); !s.ok()) {
          return s;
        }
        return parsed->number;
      case Selector::Kind::kLatest: {
        absl::StatusOr<PgResult> r =
            c.Run(pg::kSelectLatestVersion, PgParams().Bytes(serial), kWhat);
        if (!r.ok()) return r.status();
        if (r->rows() > 0 && !r->IsNull(0, 0)) return r->Int64(0, 0);
        if (absl::Status s = PgGyroExists(c, serial, kWhat); !s.ok()) return s;
        return NoVersions(serial);
      }
      case Selector::Kind::kAlias:
        break;
    }
    absl::StatusOr<PgResult> r =
        c.Run(pg::kSelectAlias, PgParams().Bytes(serial).Bytes(selector), kWhat);
    if (!r.ok()) return r.status();
    if (r->rows() > 0) return r->Int64(0, 0);
    if (absl::Status s = PgGyroExists(c, serial, kWhat); !s.ok()) return s;
    return NoSuchAlias(serial, selector);
  });
}

absl::StatusOr<Page<GyroInfo>> PostgresRegistry::ListGyros(const PageRequest& page) {
  absl::StatusOr<int> size = EffectivePageSize(page);
  if (!size.ok()) return size.status();
  absl::StatusOr<std::string> after = DecodeGyroPageToken(page.page_token);
  if (!after.ok()) return after.status();
  constexpr absl::string_view kWhat = "list gyros";
  return Read(kWhat, [&](PgConnection& c) -> absl::StatusOr<Page<GyroInfo>> {
    // One extra row tells whether a next page exists.
    absl::StatusOr<PgResult> r =
        c.Run(pg::kListGyros, PgParams().Bytes(*after).Int64(*size + 1), kWhat);
    if (!r.ok()) return r.status();
    Page<GyroInfo> result;
    for (int row = 0; row < r->rows(); ++row) {
      if (static_cast<int>(result.items.size()) == *size) {
        result.next_page_token = EncodeGyroPageToken(result.items.back().serial);
        break;
      }
      GyroInfo gyro;
      gyro.serial = r->Bytes(row, 0);
      gyro.created_at = absl::FromUnixMicros(r->Int64(row, 1));
      gyro.num_versions = r->Int64(row, 2);
      gyro.latest_version = r->Int64(row, 3);
      result.items.push_back(std::move(gyro));
    }
    return result;
  });
}

absl::StatusOr<Page<ModelVersionInfo>> PostgresRegistry::ListModels(const std::string& serial,
                                                                    const PageRequest& page) {
  absl::StatusOr<ModelPageQuery> query = CheckListModels(serial, page);
  if (!query.ok()) return query.status();
  constexpr absl::string_view kWhat = "list models";
  return Read(kWhat, [&](PgConnection& c) -> absl::StatusOr<Page<ModelVersionInfo>> {
    if (absl::Status s = PgGyroExists(c, serial, kWhat); !s.ok()) {
      return s;
    }
    absl::StatusOr<PgResult> r =
        c.Run(pg::kListModels, PgParams().Bytes(serial).Int64(query->before).Int64(query->size + 1),
              kWhat);
    if (!r.ok()) return r.status();
    Page<ModelVersionInfo> result;
    for (int row = 0; row < r->rows(); ++row) {
      if (static_cast<int>(result.items.size()) == query->size) {
        result.next_page_token = EncodeModelPageToken(serial, result.items.back().version);
        break;
      }
      result.items.push_back(pg::VersionInfoFromRow(*r, row));
    }
    return result;
  });
}

absl::StatusOr<std::vector<AliasInfo>> PostgresRegistry::ListAliases(const std::string& serial) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  constexpr absl::string_view kWhat = "list aliases";
  return Read(kWhat, [&](PgConnection& c) -> absl::StatusOr<std::vector<AliasInfo>> {
    if (absl::Status s = PgGyroExists(c, serial, kWhat); !s.ok()) {
      return s;
    }
    absl::StatusOr<PgResult> r = c.Run(pg::kListAliases, PgParams().Bytes(serial), kWhat);
    if (!r.ok()) return r.status();
    std::vector<AliasInfo> aliases;
    for (int row = 0; row < r->rows(); ++row) {
      AliasInfo alias;
      alias.alias = r->Bytes(row, 0);
      alias.version = r->Int64(row, 1);
      alias.updated_at = absl::FromUnixMicros(r->Int64(row, 2));
      aliases.push_back(std::move(alias));
    }
    return aliases;
  });
}

absl::StatusOr<std::vector<AliasEvent>> PostgresRegistry::AliasHistory(const std::string& serial,
                                                                       const std::string& alias) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  if (!alias.empty()) {
    if (absl::Status s = ValidateAlias(alias); !s.ok()) return s;
  }
  constexpr absl::string_view kWhat = "alias history";
  return Read(kWhat, [&](PgConnection& c) -> absl::StatusOr<std::vector<AliasEvent>> {
    if (absl::Status s = PgGyroExists(c, serial, kWhat); !s.ok()) return s;
    PgParams params;
    params.Bytes(serial);
    if (!alias.empty()) params.Bytes(alias);
    absl::StatusOr<PgResult> r =
        c.Run(alias.empty() ? pg::kHistoryOfSerial : pg::kHistoryOfAlias, params, kWhat);
    if (!r.ok()) return r.status();
    std::vector<AliasEvent> events;
    for (int row = 0; row < r->rows(); ++row) {
      events.push_back(pg::AliasEventFromRow(*r, row));
    }
    return events;
  });
}

absl::Status PostgresRegistry::CheckIntegrity() {
  // PostgreSQL enforces the keys and checks itself; these are the
  // registry's own invariants on top, each a query that returns the
  // offending rows as text.
  struct Check {
    const char* name;
    const char* sql;
  };
  static constexpr Check kChecks[] = {
      {"model size differs from the stored bytes",
       "SELECT serial || ' version ' || version FROM model_versions "
       "WHERE size <> length(model) LIMIT 10"},
      {"version at or above the gyro's next version",
       "SELECT v.serial || ' version ' || v.version FROM model_versions v "
       "JOIN gyros g ON g.serial = v.serial "
       "WHERE v.version >= g.next_version LIMIT 10"},
      {"alias history names a gyro that does not exist",
       "SELECT h.id::text FROM alias_history h "
       "LEFT JOIN gyros g ON g.serial = h.serial "
       "WHERE g.serial IS NULL LIMIT 10"},
      {"alias does not match its latest history row",
       "SELECT a.serial || ' ' || a.alias FROM aliases a "
       "WHERE a.version IS DISTINCT FROM (SELECT h.to_version "
       "FROM alias_history h WHERE h.serial = a.serial AND h.alias = a.alias "
       "ORDER BY h.id DESC LIMIT 1) LIMIT 10"},
  };
  constexpr absl::string_view kWhat = "check integrity";
  return Read(kWhat, [&](PgConnection& c) -> absl::Status {
    std::vector<std::string> problems;
    for (const Check& check : kChecks) {
      absl::StatusOr<PgResult> r = c.Exec(check.sql, kWhat);
      if (!r.ok()) return r.status();
      for (int row = 0; row < r->rows(); ++row) {
        problems.push_back(absl::StrCat(check.name, ": ", r->Text(row, 0)));
      }
    }
    if (problems.empty()) return absl::OkStatus();
    if (problems.size() > 10) problems.resize(10);
    return absl::DataLossError(
        absl::StrCat("registry integrity check failed: ", absl::StrJoin(problems, "; ")));
  });
}

absl::StatusOr<RegistrySize> PostgresRegistry::Size() {
  constexpr absl::string_view kWhat = "registry size";
  return Read(kWhat, [&](PgConnection& c) -> absl::StatusOr<RegistrySize> {
    absl::StatusOr<PgResult> r = c.RunSql(
        "SELECT (SELECT count(*) FROM gyros), "
        "(SELECT count(*) FROM model_versions), "
        "pg_total_relation_size('gyros') + "
        "pg_total_relation_size('model_versions') + "
        "pg_total_relation_size('aliases') + "
        "pg_total_relation_size('alias_history')",
        PgParams(), kWhat);
    if (!r.ok()) return r.status();
    RegistrySize size;
    size.gyros = r->Int64(0, 0);
    size.versions = r->Int64(0, 1);
    size.bytes = {{"db", r->Int64(0, 2)}};
    return size;
  });
}

}  // namespace gyrocomp::registry_internal
