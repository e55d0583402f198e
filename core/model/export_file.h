#ifndef GYROCOMP_CORE_MODEL_EXPORT_FILE_H_
#define GYROCOMP_CORE_MODEL_EXPORT_FILE_H_

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "absl/time/time.h"

namespace gyrocomp {

// A portable model file: one model version with its registry metadata, to
// move a model between registries or onto a navigation computer.
//
// Layout (little-endian):
//   magic "GYROEXP\0"            8 bytes
//   u32  format version          (kExportFormatVersion)
//   u64  metadata length M
//   M    metadata, UTF-8 JSON object (self-describing; see below)
//   u64  model length N
//   N    encoded model (core/model/model_codec.h, "GYROMDL" format)
//   32   SHA-256 of every byte before it
//
// Metadata keys: "format" ("gyrocomp-model-export"), "serial", "version",
// "recipe", "report_json", "data_fingerprint", "station", "notes",
// "parent_version" (number or null), "created_at" (RFC 3339, UTC),
// "model_sha256" (hex SHA-256 of the model bytes), "model_size_bytes", and,
// when the gyro has one, "scale_factor_hz_per_deg_per_h" (number; added
// without a format change: older readers ignore it, and files without it
// load with no scale factor). Unknown keys are ignored, so later writers may
// add some.
inline constexpr std::uint32_t kExportFormatVersion = 1;
inline constexpr char kExportFileExtension[] = ".gyroexp";

struct ExportedModel {
  std::string serial;
  std::int64_t version = 0;  // version in the registry it came from
  std::string recipe;
  std::string report_json;
  std::string data_fingerprint;
  std::string station;
  std::string notes;
  std::optional<std::int64_t> parent_version;
  absl::Time created_at = absl::UnixEpoch();
  // The gyro's scale factor when exported, Hz per deg/h (units.h).
  std::optional<double> scale_factor_hz_per_deg_per_h;
  std::string model_bytes;  // core model codec bytes
};

// Serialises `model` into the layout above.
std::string EncodeExportFile(const ExportedModel& model);

// Parses and verifies an export file. DATA_LOSS for truncated or corrupt
// bytes (bad magic, checksum mismatch, malformed metadata, lengths that do
// not add up, model digest mismatch); FAILED_PRECONDITION for a format
// version this build does not know. Never allocates from an unchecked
// length field.
absl::StatusOr<ExportedModel> DecodeExportFile(std::string_view bytes);

// "SERIAL_v3.gyroexp", with every byte outside [A-Za-z0-9_.-] replaced by
// '_' so the name is safe on any file system.
std::string ExportFileName(const std::string& serial, std::int64_t version);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_MODEL_EXPORT_FILE_H_
