#ifndef GYROCOMP_LOCAL_MODEL_INFO_H_
#define GYROCOMP_LOCAL_MODEL_INFO_H_

#include <cstdint>
#include <string>

#include "absl/time/time.h"

namespace gyrocomp {

// Metadata of one immutable model version (gyrocomp.v1.ModelInfo).
// Version numbers count 1, 2, 3, ... per serial in one registry; 0 is a
// model no registry has numbered (a file from `gyrocomp fit`).
struct ModelInfo {
  std::string serial;
  std::int64_t version = 0;
  std::string recipe;               // recipe that trained it
  std::string report_json;          // training report, JSON text
  std::string data_fingerprint;     // hex SHA-256 of the raw training samples
  std::string station;              // station that trained or imported it
  std::string notes;                // free text, verbatim
  std::int64_t parent_version = 0;  // lineage; 0 when none
  absl::Time created_at = absl::UnixEpoch();
  std::int64_t model_size_bytes = 0;
  // The gyro's scale factor, Hz of beat frequency per deg/h, as an export
  // file carries it (core/metrics/units.h converts); 0 when unknown (and
  // always 0 from ListModels / GetModel: see Client::GetScaleFactor).
  double scale_factor_hz_per_deg_per_h = 0.0;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_LOCAL_MODEL_INFO_H_
