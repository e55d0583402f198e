#ifndef GYROCOMP_REGISTRY_MODEL_REGISTRY_H_
#define GYROCOMP_REGISTRY_MODEL_REGISTRY_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "core/base/serial.h"
#include "core/metrics/series_comparison.h"
#include "registry/registry_change.h"

namespace gyrocomp {

// Metadata of one immutable model version. Versions are numbered 1, 2, 3, ...
// per serial and never change once written.
struct ModelVersionInfo {
  std::string serial;
  std::int64_t version = 0;
  std::string recipe;                          // recipe name that trained it
  std::string report_json;                     // training report (JSON text)
  std::string data_fingerprint;                // hex SHA-256 of the training data
  std::string station;                         // station id that trained / imported it
  std::string notes;                           // free text, stored verbatim
  std::optional<std::int64_t> parent_version;  // lineage, if any
  absl::Time created_at;
  std::int64_t model_size_bytes = 0;
};

// A version with its encoded model bytes (core/model/model_codec.h).
struct StoredModel {
  ModelVersionInfo info;
  std::string model_bytes;  // empty unless asked for
};

// What a caller hands in to create the next version.
struct NewModelVersion {
  std::string serial;
  std::string model_bytes;
  std::string recipe;
  std::string report_json;
  std::string data_fingerprint;
  std::string station;
  std::string notes;
  std::optional<std::int64_t> parent_version;
  // When set, this alias is pointed at the new version in the same
  // transaction (and the move is recorded in the history).
  std::optional<std::string> set_alias;
  // When set, the gyro's scale factor (Hz of beat frequency per deg/h) is
  // set to it in the same transaction; a history row is appended when that
  // changes the stored value.
  std::optional<double> set_scale_factor_hz_per_deg_per_h;
  std::string actor;  // who asked (token name or station); for history
};

struct AliasInfo {
  std::string alias;
  std::int64_t version = 0;
  absl::Time updated_at;
};

// One alias move. from_version is nullopt when the alias was created;
// to_version is nullopt when it was removed.
struct AliasEvent {
  std::int64_t id = 0;  // monotonically increasing per registry
  std::string serial;
  std::string alias;
  std::optional<std::int64_t> from_version;
  std::optional<std::int64_t> to_version;
  std::string actor;
  absl::Time at;
};

// One change of a gyro's scale factor (Hz of beat frequency per deg/h).
// from is nullopt when the gyro had none; to is nullopt when it was cleared.
struct ScaleFactorEvent {
  std::int64_t id = 0;  // monotonically increasing per registry
  std::string serial;
  std::optional<double> from_hz_per_deg_per_h;
  std::optional<double> to_hz_per_deg_per_h;
  std::string actor;
  absl::Time at;
};

// A drift alarm of a Compensate stream as the registry keeps it
// (server/engine/alarm_hub.h). The evidence is opaque text to the registry:
// "key=value" pairs separated by spaces (server/engine/alarm_evidence.h).
struct StoredAlarm {
  std::int64_t id = 0;  // assigned by AppendAlarm, increasing per registry
  std::string serial;
  std::int64_t version = 0;  // the model version the stream ran
  bool raised = false;       // false: cleared
  std::string peer;          // the stream's client
  absl::Time at;
  std::string evidence;
};

struct GyroInfo {
  std::string serial;
  std::int64_t num_versions = 0;
  std::int64_t latest_version = 0;
  absl::Time created_at;
};

// How big a registry is: its gyros, its existing (not deleted) versions,
// and the bytes its store occupies by part: SQLite "db" and "wal" (the
// database file and its write-ahead log), PostgreSQL "db" (the registry's
// tables with their indexes and out-of-line storage, on the server).
struct RegistrySize {
  std::int64_t gyros = 0;
  std::int64_t versions = 0;
  std::vector<std::pair<std::string, std::int64_t>> bytes;
};

// The live comparison of a shadow model with the primary model of
// Compensate streams, for one (serial, primary version, shadow version): the
// additive sums of both compensated series (core/metrics/series_comparison.h).
// Several streams and replicas add their sums into one row.
struct ShadowComparison {
  std::string serial;
  std::int64_t primary_version = 0;
  std::int64_t shadow_version = 0;
  // The models' sample period, s (Allan tau = 2^octave * sample_period_s);
  // kept from the first addition.
  double sample_period_s = 0.0;
  ComparisonSums sums;
  absl::Time updated_at;  // last addition (set by the registry)
};

// Keyset paging: an empty page_token starts at the beginning; the returned
// next_page_token is empty on the last page. page_size 0 means the default
// (100); at most 1000.
struct PageRequest {
  int page_size = 0;
  std::string page_token;
};
template <typename T>
struct Page {
  std::vector<T> items;
  std::string next_page_token;
};

// The model registry: gyros, immutable model versions, aliases and their
// history. Implementations are safe to call from many threads at once and
// from several processes sharing one store.
//
// Errors: INVALID_ARGUMENT for a malformed serial (see ValidateSerial),
// alias (see ValidateAlias), version number (< 1), selector, page size or
// page token; NOT_FOUND for an unknown serial, version or alias (the message
// names which); FAILED_PRECONDITION for a compare-and-set mismatch or
// deleting an aliased version; RESOURCE_EXHAUSTED when the store is full;
// UNAVAILABLE when the store cannot be reached or stays busy (safe to retry);
// DATA_LOSS when the store is corrupt; INTERNAL otherwise.
// Text fields (notes, recipe, actor, ...) and model bytes are stored and
// returned byte for byte. Times are stored with microsecond resolution.
class ModelRegistry {
 public:
  virtual ~ModelRegistry() = default;

  // Writes the next version of `serial` (creating the gyro on first use) in
  // one transaction: after a crash the version is there entirely or not at
  // all. Concurrent calls for one serial get distinct consecutive versions.
  // Returns the stored metadata (version, created_at, model_size_bytes
  // filled in). INVALID_ARGUMENT for a malformed serial or set_alias, empty
  // or oversized (SQLite: > 1e9 bytes) model_bytes, or parent_version < 1
  // (parent_version is lineage only: it is not required to exist, e.g. for
  // imported models). With set_alias the alias moves unconditionally and one
  // history row is appended; a failure anywhere leaves nothing behind (no gyro,
  // version, alias or history, and the version number is not consumed).
  virtual absl::StatusOr<ModelVersionInfo> PutVersion(const NewModelVersion& version) = 0;

  // One version; model_bytes only when include_model. NOT_FOUND names the
  // serial (unknown gyro) or the version (deleted or never written).
  virtual absl::StatusOr<StoredModel> GetVersion(const std::string& serial, std::int64_t version,
                                                 bool include_model) = 0;

  // Resolves a selector: a decimal version number (must exist), "latest"
  // (the highest existing version), or an alias name. NOT_FOUND names what
  // was not found; INVALID_ARGUMENT for an empty selector, version 0, a
  // number out of int64 range or a malformed alias.
  virtual absl::StatusOr<std::int64_t> Resolve(const std::string& serial,
                                               const std::string& selector) = 0;

  // Gyros in ascending byte order of serial. num_versions and
  // latest_version count existing (not deleted) versions; 0 when none.
  virtual absl::StatusOr<Page<GyroInfo>> ListGyros(const PageRequest& page) = 0;
  // Newest version first. NOT_FOUND for an unknown serial; INVALID_ARGUMENT
  // for a page token of another serial's listing.
  virtual absl::StatusOr<Page<ModelVersionInfo>> ListModels(const std::string& serial,
                                                            const PageRequest& page) = 0;

  // Points `alias` at `version` (which must exist). When expected_version is
  // set, the move happens only if the alias currently points there
  // (expected 0 = the alias must not exist yet); otherwise
  // FAILED_PRECONDITION naming the actual current version. Every successful
  // call appends one history row in the same transaction (also when the
  // alias already pointed at `version`) and returns it.
  // NOT_FOUND names the serial or version; INVALID_ARGUMENT for version < 1
  // or expected_version < 0.
  virtual absl::StatusOr<AliasEvent> SetAlias(const std::string& serial, const std::string& alias,
                                              std::int64_t version,
                                              std::optional<std::int64_t> expected_version,
                                              const std::string& actor) = 0;
  // Sorted by alias name. NOT_FOUND for an unknown serial.
  virtual absl::StatusOr<std::vector<AliasInfo>> ListAliases(const std::string& serial) = 0;
  // Oldest first; alias empty means every alias of the serial. NOT_FOUND
  // for an unknown serial; an alias that never existed has an empty
  // history.
  virtual absl::StatusOr<std::vector<AliasEvent>> AliasHistory(const std::string& serial,
                                                               const std::string& alias) = 0;

  // Sets (a value) or clears (nullopt) the gyro's scale factor, Hz of beat
  // frequency per deg/h, and appends one history row in the same
  // transaction (also when the value does not change); returns it. Values
  // are stored exactly (bit for bit). INVALID_ARGUMENT for a malformed
  // serial or a value that is not finite and > 0; NOT_FOUND for an unknown
  // serial (a gyro exists once its first version is written).
  virtual absl::StatusOr<ScaleFactorEvent> SetScaleFactor(const std::string& serial,
                                                          std::optional<double> hz_per_deg_per_h,
                                                          const std::string& actor) = 0;
  // The gyro's scale factor; nullopt when it has none. NOT_FOUND for an
  // unknown serial.
  virtual absl::StatusOr<std::optional<double>> GetScaleFactor(const std::string& serial) = 0;
  // Every change of it, oldest first. NOT_FOUND for an unknown serial.
  virtual absl::StatusOr<std::vector<ScaleFactorEvent>> ScaleFactorHistory(
      const std::string& serial) = 0;

  // Appends a drift alarm (its id is ignored) and returns the id given to
  // it. INVALID_ARGUMENT for a malformed serial, a version < 1, a peer
  // over 1024 or evidence over 4096 bytes; NOT_FOUND for an unknown serial.
  virtual absl::StatusOr<std::int64_t> AppendAlarm(const StoredAlarm& alarm) = 0;
  // The newest `limit` (1..1000, else INVALID_ARGUMENT) alarms whose serial
  // starts with serial_prefix, newest first.
  virtual absl::StatusOr<std::vector<StoredAlarm>> ListAlarms(const std::string& serial_prefix,
                                                              int limit) = 0;
  // Adds `delta`'s sums to the stored comparison of (serial,
  // primary_version, shadow_version), creating it on first use, in one
  // transaction (one INSERT ... ON CONFLICT DO UPDATE adding each column per
  // row), so concurrent additions from any replica all count.
  // INVALID_ARGUMENT for a malformed serial, a version < 1, equal versions,
  // negative counts or a sample period that is not finite and > 0;
  // NOT_FOUND for an unknown serial. The versions need not exist any more.
  virtual absl::Status AddShadowComparison(const ShadowComparison& delta) = 0;
  // Every stored comparison of the gyro, by primary then shadow version.
  // NOT_FOUND for an unknown serial.
  virtual absl::StatusOr<std::vector<ShadowComparison>> ListShadowComparisons(
      const std::string& serial) = 0;

  // Deletes a version. FAILED_PRECONDITION (naming the aliases) while any
  // alias points at it; NOT_FOUND names the serial or version. Version
  // numbers are never reused. The gyro itself stays.
  virtual absl::Status DeleteVersion(const std::string& serial, std::int64_t version) = 0;

  // Runs the store's own consistency check (SQLite: PRAGMA integrity_check
  // and foreign_key_check). DATA_LOSS listing the problems when it fails.
  virtual absl::Status CheckIntegrity() = 0;

  // Counts and storage bytes as of now (one snapshot for the counts).
  virtual absl::StatusOr<RegistrySize> Size() = 0;

  // Starts delivering the committed changes of every instance sharing the
  // store (this one included) to `watcher`, first calling
  // watcher->OnFeedState(true) once listening. At most one watcher per
  // instance. UNIMPLEMENTED when the backend has no change feed (SQLite:
  // callers then read the store every time); FAILED_PRECONDITION when a
  // watcher is already set.
  // REQUIRES: watcher outlives this registry.
  virtual absl::Status Watch(RegistryWatcher* watcher) {
    (void)watcher;
    return absl::UnimplementedError("this registry backend has no change feed");
  }
};

// Serial numbers: ValidateSerial in core/base/serial.h.
// Alias names: 1..64 bytes of [A-Za-z0-9_.-], starting with a letter, and
// not "latest" or all digits (those are selectors). Case-sensitive.
absl::Status ValidateAlias(const std::string& alias);

}  // namespace gyrocomp

#endif  // GYROCOMP_REGISTRY_MODEL_REGISTRY_H_
