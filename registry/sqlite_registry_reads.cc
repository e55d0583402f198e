// SqliteRegistry's reads: GetVersion, Resolve, listings, history, integrity,
// size.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/time/time.h"
#include "registry/page_token.h"
#include "registry/request_checks.h"
#include "registry/sqlite_registry_impl.h"
#include "registry/sqlite_statements.h"

namespace gyrocomp::registry_internal {

absl::Status GyroExists(Connection& c, const std::string& serial) {
  ScopedStatement q(c.statements().select_gyro);
  q->bind(1, serial);
  if (q->executeStep()) return absl::OkStatus();
  return NoSuchGyro(serial);
}

bool VersionExists(Connection& c, const std::string& serial, std::int64_t version) {
  ScopedStatement q(c.statements().select_version_info);
  q->bind(1, serial);
  q->bind(2, version);
  return q->executeStep();
}

absl::Status VersionNotFound(Connection& c, const std::string& serial, std::int64_t version) {
  if (absl::Status s = GyroExists(c, serial); !s.ok()) return s;
  return NoSuchVersion(serial, version);
}

absl::StatusOr<StoredModel> SqliteRegistry::GetVersion(const std::string& serial,
                                                       std::int64_t version, bool include_model) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  if (absl::Status s = ValidateVersionNumber(version); !s.ok()) return s;
  return Read("get version", [&](Connection& c) -> absl::StatusOr<StoredModel> {
    Statements& s = c.statements();
    StoredModel stored;
    {
      ScopedStatement q(include_model ? s.select_version_with_model : s.select_version_info);
      q->bind(1, serial);
      q->bind(2, version);
      if (q->executeStep()) {
        stored.info = VersionInfoFromRow(*q);
        if (include_model) stored.model_bytes = ModelBytesFromRow(*q);
        return stored;
      }
    }
    return VersionNotFound(c, serial, version);
  });
}

absl::StatusOr<std::int64_t> SqliteRegistry::Resolve(const std::string& serial,
                                                     const std::string& selector) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  absl::StatusOr<Selector> parsed = ParseSelector(selector);
  if (!parsed.ok()) return parsed.status();
  const bool is_number = parsed->kind == Selector::Kind::kNumber;
  const std::int64_t number = parsed->number;
  return Read("resolve", [&](Connection& c) -> absl::StatusOr<std::int64_t> {
    Statements& s = c.statements();
    if (is_number) {
      if (VersionExists(c, serial, number)) return number;
      return VersionNotFound(c, serial, number);
    }
    if (parsed->kind == Selector::Kind::kLatest) {
      {
        ScopedStatement q(s.select_latest_version);
        q->bind(1, serial);
        if (q->executeStep() && !q->getColumn(0).isNull()) {
          return q->getColumn(0).getInt64();
        }
      }
      if (absl::Status st = GyroExists(c, serial); !st.ok()) return st;
      return NoVersions(serial);
    }
    {
      ScopedStatement q(s.select_alias);
      q->bind(1, serial);
      q->bind(2, selector);
      if (q->executeStep()) return q->getColumn(0).getInt64();
    }
    if (absl::Status st = GyroExists(c, serial); !st.ok()) return st;
    return NoSuchAlias(serial, selector);
  });
}

absl::StatusOr<Page<GyroInfo>> SqliteRegistry::ListGyros(const PageRequest& page) {
  absl::StatusOr<int> size = EffectivePageSize(page);
  if (!size.ok()) return size.status();
  absl::StatusOr<std::string> after = DecodeGyroPageToken(page.page_token);
  if (!after.ok()) return after.status();
  return Read("list gyros", [&](Connection& c) -> absl::StatusOr<Page<GyroInfo>> {
    Page<GyroInfo> result;
    ScopedStatement q(c.statements().list_gyros);
    q->bind(1, *after);
    q->bind(2,
            *size + 1);  // one extra row tells whether a next page exists
    while (q->executeStep()) {
      if (static_cast<int>(result.items.size()) == *size) {
        result.next_page_token = EncodeGyroPageToken(result.items.back().serial);
        break;
      }
      GyroInfo gyro;
      gyro.serial = q->getColumn(0).getString();
      gyro.created_at = absl::FromUnixMicros(q->getColumn(1).getInt64());
      gyro.num_versions = q->getColumn(2).getInt64();
      gyro.latest_version = q->getColumn(3).getInt64();
      result.items.push_back(std::move(gyro));
    }
    return result;
  });
}

absl::StatusOr<Page<ModelVersionInfo>> SqliteRegistry::ListModels(const std::string& serial,
                                                                  const PageRequest& page) {
  absl::StatusOr<ModelPageQuery> query = CheckListModels(serial, page);
  if (!query.ok()) return query.status();
  return Read("list models", [&](Connection& c) -> absl::StatusOr<Page<ModelVersionInfo>> {
    if (absl::Status s = GyroExists(c, serial); !s.ok()) return s;
    Page<ModelVersionInfo> result;
    ScopedStatement q(c.statements().list_models);
    q->bind(1, serial);
    q->bind(2, query->before);
    q->bind(3, query->size + 1);
    while (q->executeStep()) {
      if (static_cast<int>(result.items.size()) == query->size) {
        result.next_page_token = EncodeModelPageToken(serial, result.items.back().version);
        break;
      }
      result.items.push_back(VersionInfoFromRow(*q));
    }
    return result;
  });
}

absl::StatusOr<std::vector<AliasInfo>> SqliteRegistry::ListAliases(const std::string& serial) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  return Read("list aliases", [&](Connection& c) -> absl::StatusOr<std::vector<AliasInfo>> {
    if (absl::Status s = GyroExists(c, serial); !s.ok()) return s;
    std::vector<AliasInfo> aliases;
    ScopedStatement q(c.statements().list_aliases);
    q->bind(1, serial);
    while (q->executeStep()) {
      AliasInfo alias;
      alias.alias = q->getColumn(0).getString();
      alias.version = q->getColumn(1).getInt64();
      alias.updated_at = absl::FromUnixMicros(q->getColumn(2).getInt64());
      aliases.push_back(std::move(alias));
    }
    return aliases;
  });
}

absl::StatusOr<std::vector<AliasEvent>> SqliteRegistry::AliasHistory(const std::string& serial,
                                                                     const std::string& alias) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  if (!alias.empty()) {
    if (absl::Status s = ValidateAlias(alias); !s.ok()) return s;
  }
  return Read("alias history", [&](Connection& c) -> absl::StatusOr<std::vector<AliasEvent>> {
    if (absl::Status s = GyroExists(c, serial); !s.ok()) return s;
    Statements& s = c.statements();
    std::vector<AliasEvent> events;
    ScopedStatement q(alias.empty() ? s.history_of_serial : s.history_of_alias);
    q->bind(1, serial);
    if (!alias.empty()) q->bind(2, alias);
    while (q->executeStep()) events.push_back(AliasEventFromRow(*q));
    return events;
  });
}

absl::Status SqliteRegistry::CheckIntegrity() {
  return Read("check integrity", [&](Connection& c) -> absl::Status {
    std::vector<std::string> problems;
    {
      ScopedStatement q(c.statements().integrity_check);
      while (q->executeStep()) {
        const std::string line = q->getColumn(0).getString();
        if (line != "ok") problems.push_back(line);
      }
    }
    {
      ScopedStatement q(c.statements().foreign_key_check);
      while (q->executeStep()) {
        problems.push_back(absl::StrCat("foreign key violation in ", q->getColumn(0).getString(),
                                        " row ", q->getColumn(1).getString(), " -> ",
                                        q->getColumn(2).getString()));
      }
    }
    if (problems.empty()) return absl::OkStatus();
    if (problems.size() > 10) problems.resize(10);
    return absl::DataLossError(
        absl::StrCat("registry integrity check failed: ", absl::StrJoin(problems, "; ")));
  });
}

namespace {

// Bytes of a file, 0 when it does not exist (no write-ahead log yet).
std::int64_t FileBytes(const std::string& path) {
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  return error ? 0 : static_cast<std::int64_t>(size);
}

}  // namespace

absl::StatusOr<RegistrySize> SqliteRegistry::Size() {
  return Read("registry size", [&](Connection& c) -> absl::StatusOr<RegistrySize> {
    RegistrySize size;
    SQLite::Statement q(c.db(),
                        "SELECT (SELECT count(*) FROM gyros), "
                        "(SELECT count(*) FROM model_versions)");
    if (q.executeStep()) {
      size.gyros = q.getColumn(0).getInt64();
      size.versions = q.getColumn(1).getInt64();
    }
    const std::string file = c.db().getFilename();
    size.bytes = {{"db", FileBytes(file)}, {"wal", FileBytes(file + "-wal")}};
    return size;
  });
}

}  // namespace gyrocomp::registry_internal
