#ifndef GYROCOMP_CLIENT_REGISTRY_TYPES_H_
#define GYROCOMP_CLIENT_REGISTRY_TYPES_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/time/time.h"
#include "core/metrics/series_comparison.h"
#include "local/model_info.h"

namespace gyrocomp {

// Client-side copies of the Registry service's messages (registry.proto).
// Version numbers are 1, 2, 3, ... per serial; 0 means "none".

// One change of a gyro's scale factor (gyrocomp.v1.ScaleFactorEvent).
struct ScaleFactorChange {
  std::int64_t id = 0;
  std::string serial;
  double from_hz_per_deg_per_h = 0.0;  // 0 when the gyro had none
  double to_hz_per_deg_per_h = 0.0;    // 0 when cleared
  std::string actor;
  absl::Time at = absl::UnixEpoch();
};

// A gyro's scale factor and its history (gyrocomp.v1.GetScaleFactorResponse).
struct GyroScaleFactor {
  double hz_per_deg_per_h = 0.0;           // 0 when none
  double arcsec_per_pulse = 0.0;           // 1 / hz_per_deg_per_h; 0 when none
  std::vector<ScaleFactorChange> history;  // oldest first
};

// The live comparison of a shadow version with a primary version
// (gyrocomp.v1.ModelComparison): both compensated series' std, flags and
// Allan deviation over every shadowed sample so far.
struct ModelComparison {
  std::int64_t primary_version = 0;
  std::int64_t shadow_version = 0;
  double sample_period_s = 0.0;
  ComparisonSummary summary;  // std_ratio < 1: the shadow is ahead
  absl::Time updated_at = absl::UnixEpoch();
};

// One gyro in the registry (gyrocomp.v1.GyroSummary).
struct GyroSummary {
  std::string serial;
  std::int64_t num_versions = 0;    // versions currently stored
  std::int64_t latest_version = 0;  // highest version ever written
  absl::Time created_at = absl::UnixEpoch();
};

// One version with its aliases and, when asked for, the encoded model
// (core/model/model_codec.h bytes; LocalCompensator::FromModelBytes loads
// them).
struct ModelDetails {
  ModelInfo info;
  std::string model_bytes;           // empty unless include_model
  std::vector<std::string> aliases;  // aliases pointing at this version
};

// Where one alias points (gyrocomp.v1.AliasInfo).
struct AliasBinding {
  std::string alias;
  std::int64_t version = 0;
  absl::Time updated_at = absl::UnixEpoch();
};

// One move of an alias (gyrocomp.v1.AliasEvent).
struct AliasMove {
  std::int64_t id = 0;  // increasing within the registry
  std::string serial;
  std::string alias;
  std::int64_t from_version = 0;  // 0 when the alias was created
  std::int64_t to_version = 0;    // 0 when the alias was removed
  std::string actor;              // token name or station that moved it
  absl::Time at = absl::UnixEpoch();
};

// Keyset paging: an empty page_token starts at the beginning; pass the
// previous page's next_page_token for the next page. page_size 0 means the
// server's default (100); at most 1000.
struct PageOptions {
  int page_size = 0;
  std::string page_token;
};

struct GyroPage {
  std::vector<GyroSummary> gyros;
  std::string next_page_token;  // empty on the last page
};

struct ModelPage {
  std::vector<ModelInfo> models;  // newest first
  std::string next_page_token;    // empty on the last page
};

// A portable export file (format "GYROEXP", core/model/export_file.h).
struct ExportedModelFile {
  std::string file_bytes;
  std::string file_name;  // suggested name, e.g. "GYRO-17_v3.gyroexp"
  ModelInfo info;
};

// Outcome of Client::ImportModel.
struct ImportResult {
  ModelInfo info;                   // the new local version
  std::int64_t source_version = 0;  // version in the exporting registry
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CLIENT_REGISTRY_TYPES_H_
