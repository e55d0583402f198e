#ifndef GYROCOMP_REGISTRY_REQUEST_CHECKS_H_
#define GYROCOMP_REGISTRY_REQUEST_CHECKS_H_

// Argument checks and messages every ModelRegistry backend shares, so the
// backends agree on what is rejected and how it is worded. Internal to the
// registry library.

#include <cstdint>
#include <optional>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "registry/model_registry.h"

namespace gyrocomp::registry_internal {

// Largest model accepted by every backend, bytes (PostgreSQL's bytea holds
// at most 1 GiB; SQLite's default blob limit is 1e9 bytes).
inline constexpr std::size_t kMaxModelBytes = 1000 * 1000 * 1000;

// INVALID_ARGUMENT unless version >= 1.
absl::Status ValidateVersionNumber(std::int64_t version);

// AppendAlarm's and ListAlarms' argument checks (model_registry.h).
absl::Status ValidateAlarm(const StoredAlarm& alarm);
absl::Status ValidateAlarmQuery(const std::string& serial_prefix, int limit);

// PutVersion's argument checks: serial, non-empty model of at most
// kMaxModelBytes, parent_version >= 1 when set, a valid set_alias and
// set_scale_factor_hz_per_deg_per_h.
absl::Status ValidateNewVersion(const NewModelVersion& v);

// SetAlias's argument checks: serial, alias, version >= 1 and
// expected_version >= 0 when set.
absl::Status ValidateSetAlias(const std::string& serial, const std::string& alias,
                              std::int64_t version, std::optional<std::int64_t> expected_version);

// ListModels' argument checks: serial, page size and page token. The rows
// to read: at most `size`, versions below `before`.
struct ModelPageQuery {
  int size = 0;
  std::int64_t before = 0;
};
absl::StatusOr<ModelPageQuery> CheckListModels(const std::string& serial, const PageRequest& page);

// A Resolve selector after its checks.
struct Selector {
  enum class Kind { kNumber, kLatest, kAlias };
  Kind kind = Kind::kLatest;
  std::int64_t number = 0;  // kNumber only
};
// INVALID_ARGUMENT for an empty selector, version 0, a number out of int64
// range or a malformed alias (see ModelRegistry::Resolve).
absl::StatusOr<Selector> ParseSelector(const std::string& selector);

// The compare-and-set check of SetAlias: OK when `expected` is unset or
// matches `current` (expected 0 = must not exist); FAILED_PRECONDITION
// naming both otherwise.
absl::Status CheckExpectedAlias(const std::string& serial, const std::string& alias,
                                std::optional<std::int64_t> current,
                                std::optional<std::int64_t> expected);

// The metadata of `v` stored as `version` at `now_us` (microseconds since
// the epoch), as PutVersion returns it.
ModelVersionInfo InfoOfNewVersion(const NewModelVersion& v, std::int64_t version,
                                  std::int64_t now_us);
// The history row of an alias move, as SetAlias returns it.
AliasEvent MoveEvent(std::int64_t id, const std::string& serial, const std::string& alias,
                     std::optional<std::int64_t> from_version, std::int64_t to_version,
                     const std::string& actor, std::int64_t now_us);

// NOT_FOUND messages, worded alike by every backend.
absl::Status NoSuchGyro(const std::string& serial);
absl::Status NoSuchVersion(const std::string& serial, std::int64_t version);
absl::Status NoVersions(const std::string& serial);
absl::Status NoSuchAlias(const std::string& serial, const std::string& alias);
// FAILED_PRECONDITION for deleting a version aliases point at;
// `aliases` is the comma-separated sorted list.
absl::Status VersionIsAliased(const std::string& serial, std::int64_t version,
                              const std::string& aliases);

}  // namespace gyrocomp::registry_internal

#endif  // GYROCOMP_REGISTRY_REQUEST_CHECKS_H_
