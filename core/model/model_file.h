#ifndef GYROCOMP_CORE_MODEL_MODEL_FILE_H_
#define GYROCOMP_CORE_MODEL_MODEL_FILE_H_

#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "core/model/export_file.h"
#include "core/model/model.h"

namespace gyrocomp {

// The one portable model file: the versioned, checksummed layout of
// core/model/export_file.h ("GYROEXP"), carrying the serial, recipe,
// training report, data fingerprint and the model itself (whose codec bytes
// hold the preprocessing and the live path's settings). `gyrocomp fit` and
// `gyrocomp models export` write it; `models import`, `apply`, `score`,
// `plot`, the server's ImportModel and LocalCompensator read it.
//
// Files of the bare model codec ("GYROMDL", what `gyrocomp fit` wrote
// before it wrote this layout) still load: as a file of the model's serial
// and recipe, version 0, no report, created at the Unix epoch.
struct ModelFile {
  ExportedModel file;  // metadata and model bytes as stored
  Model model;         // file.model_bytes, decoded
};

// Decodes the bytes of either format. DATA_LOSS for truncated or corrupt
// bytes (export_file.h's checks, or a model that does not decode);
// FAILED_PRECONDITION for a format or model codec version this build does
// not know.
absl::StatusOr<ModelFile> DecodeModelFile(std::string_view bytes);

// Reads and decodes `path`: ReadFile's errors (core/base/file_io.h), or
// DecodeModelFile's with the path in the message.
absl::StatusOr<ModelFile> LoadModelFile(const std::string& path);

// Writes `file` in the export layout, atomically (WriteFileAtomically's
// errors).
absl::Status SaveModelFile(const std::string& path, const ExportedModel& file);

// The file of a model trained outside a registry (`gyrocomp fit`): the
// model's serial and recipe, version 0 (no registry has numbered it),
// `report_json` and `data_fingerprint` as the training produced them.
ExportedModel OfflineModelFile(const Model& model, std::string report_json,
                               std::string data_fingerprint, absl::Time created_at);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_MODEL_MODEL_FILE_H_
