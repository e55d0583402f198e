#include "registry/request_checks.h"

#include <cstdint>
#include <optional>
#include <string>

#include "absl/strings/ascii.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/time/time.h"
#include "registry/page_token.h"
#include "registry/scale_factor_text.h"

namespace gyrocomp::registry_internal {
namespace {

bool AllDigits(const std::string& s) {
  for (char ch : s) {
    if (!absl::ascii_isdigit(static_cast<unsigned char>(ch))) return false;
  }
  return !s.empty();
}

std::string Describe(std::optional<std::int64_t> version) {
  return version.has_value() ? absl::StrCat("version ", *version)
                             : std::string("nothing (it does not exist)");
}

}  // namespace

absl::Status ValidateVersionNumber(std::int64_t version) {
  if (version >= 1) return absl::OkStatus();
  return absl::InvalidArgumentError(absl::StrCat("version is ", version, "; versions start at 1"));
}

absl::Status ValidateNewVersion(const NewModelVersion& v) {
  if (absl::Status s = ValidateSerial(v.serial); !s.ok()) return s;
  if (v.model_bytes.empty()) {
    return absl::InvalidArgumentError("model_bytes is empty");
  }
  if (v.model_bytes.size() > kMaxModelBytes) {
    return absl::InvalidArgumentError(absl::StrCat("model_bytes is ", v.model_bytes.size(),
                                                   " bytes; too large for the registry"));
  }
  if (v.parent_version.has_value() && *v.parent_version < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("parent_version is ", *v.parent_version, "; versions start at 1"));
  }
  if (absl::Status s = ValidateScaleFactor(v.set_scale_factor_hz_per_deg_per_h); !s.ok()) {
    return s;
  }
  if (v.set_alias.has_value()) return ValidateAlias(*v.set_alias);
  return absl::OkStatus();
}

absl::Status ValidateSetAlias(const std::string& serial, const std::string& alias,
                              std::int64_t version, std::optional<std::int64_t> expected_version) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  if (absl::Status s = ValidateAlias(alias); !s.ok()) return s;
  if (absl::Status s = ValidateVersionNumber(version); !s.ok()) return s;
  if (expected_version.has_value() && *expected_version < 0) {
    return absl::InvalidArgumentError(absl::StrCat("expected_version is ", *expected_version,
                                                   "; use 0 for \"alias must not exist yet\""));
  }
  return absl::OkStatus();
}

absl::StatusOr<Selector> ParseSelector(const std::string& selector) {
  if (selector.empty()) {
    return absl::InvalidArgumentError(
        "selector is empty; use a version number, \"latest\" or an alias");
  }
  Selector parsed;
  if (AllDigits(selector)) {
    if (!absl::SimpleAtoi(selector, &parsed.number)) {
      return absl::InvalidArgumentError(absl::StrCat("version \"", selector, "\" is out of range"));
    }
    if (absl::Status s = ValidateVersionNumber(parsed.number); !s.ok()) {
      return s;
    }
    parsed.kind = Selector::Kind::kNumber;
    return parsed;
  }
  if (selector == "latest") {
    parsed.kind = Selector::Kind::kLatest;
    return parsed;
  }
  if (absl::Status s = ValidateAlias(selector); !s.ok()) return s;
  parsed.kind = Selector::Kind::kAlias;
  return parsed;
}

absl::Status CheckExpectedAlias(const std::string& serial, const std::string& alias,
                                std::optional<std::int64_t> current,
                                std::optional<std::int64_t> expected) {
  if (!expected.has_value()) return absl::OkStatus();
  const std::optional<std::int64_t> wanted = *expected == 0 ? std::nullopt : expected;
  if (current == wanted) return absl::OkStatus();
  return absl::FailedPreconditionError(
      absl::StrCat("alias \"", alias, "\" of gyro \"", serial, "\" points at ", Describe(current),
                   ", expected ", Describe(wanted), "; it was moved meanwhile, re-read and retry"));
}

ModelVersionInfo InfoOfNewVersion(const NewModelVersion& v, std::int64_t version,
                                  std::int64_t now_us) {
  ModelVersionInfo info;
  info.serial = v.serial;
  info.version = version;
  info.recipe = v.recipe;
  info.report_json = v.report_json;
  info.data_fingerprint = v.data_fingerprint;
  info.station = v.station;
  info.notes = v.notes;
  info.parent_version = v.parent_version;
  info.created_at = absl::FromUnixMicros(now_us);
  info.model_size_bytes = static_cast<std::int64_t>(v.model_bytes.size());
  return info;
}

AliasEvent MoveEvent(std::int64_t id, const std::string& serial, const std::string& alias,
                     std::optional<std::int64_t> from_version, std::int64_t to_version,
                     const std::string& actor, std::int64_t now_us) {
  AliasEvent event;
  event.id = id;
  event.serial = serial;
  event.alias = alias;
  event.from_version = from_version;
  event.to_version = to_version;
  event.actor = actor;
  event.at = absl::FromUnixMicros(now_us);
  return event;
}

absl::Status NoSuchGyro(const std::string& serial) {
  return absl::NotFoundError(absl::StrCat("no gyro with serial \"", serial, "\""));
}

absl::Status NoSuchVersion(const std::string& serial, std::int64_t version) {
  return absl::NotFoundError(absl::StrCat("gyro \"", serial, "\" has no version ", version));
}

absl::Status NoVersions(const std::string& serial) {
  return absl::NotFoundError(absl::StrCat("gyro \"", serial, "\" has no versions"));
}

absl::Status NoSuchAlias(const std::string& serial, const std::string& alias) {
  return absl::NotFoundError(absl::StrCat("gyro \"", serial, "\" has no alias \"", alias, "\""));
}

absl::Status VersionIsAliased(const std::string& serial, std::int64_t version,
                              const std::string& aliases) {
  return absl::FailedPreconditionError(absl::StrCat("version ", version, " of gyro \"", serial,
                                                    "\" is the target of alias ", aliases,
                                                    "; move the alias to another version first"));
}

absl::StatusOr<ModelPageQuery> CheckListModels(const std::string& serial, const PageRequest& page) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  absl::StatusOr<int> size = EffectivePageSize(page);
  if (!size.ok()) return size.status();
  absl::StatusOr<std::int64_t> before = DecodeModelPageToken(page.page_token, serial);
  if (!before.ok()) return before.status();
  return ModelPageQuery{*size, *before};
}

absl::Status ValidateAlarm(const StoredAlarm& alarm) {
  if (absl::Status s = ValidateSerial(alarm.serial); !s.ok()) return s;
  if (absl::Status s = ValidateVersionNumber(alarm.version); !s.ok()) return s;
  if (alarm.peer.size() > 1024) {
    return absl::InvalidArgumentError(
        absl::StrCat("alarm peer of ", alarm.peer.size(), " bytes is over 1024"));
  }
  if (alarm.evidence.size() > 4096) {
    return absl::InvalidArgumentError(
        absl::StrCat("alarm evidence of ", alarm.evidence.size(), " bytes is over 4096"));
  }
  return absl::OkStatus();
}

absl::Status ValidateAlarmQuery(const std::string& serial_prefix, int limit) {
  if (limit < 1 || limit > 1000) {
    return absl::InvalidArgumentError(absl::StrCat("alarm limit ", limit, " is outside 1..1000"));
  }
  if (serial_prefix.size() > 64) {
    return absl::InvalidArgumentError("serial prefix is longer than a serial (64 bytes)");
  }
  return absl::OkStatus();
}

}  // namespace gyrocomp::registry_internal
