#ifndef GYROCOMP_SERVER_ENGINE_MODEL_TRANSFER_H_
#define GYROCOMP_SERVER_ENGINE_MODEL_TRANSFER_H_

#include <cstdint>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "core/model/export_file.h"
#include "registry/model_registry.h"
#include "server/engine/model_store.h"
#include "server/engine/version_selection.h"

namespace gyrocomp {

// Moving a model version between registries through the portable export
// file (core/model/export_file.h): the registry's record <-> the file's
// fields, in one place.

// The selected version as an export file's contents (EncodeExportFile
// writes it). Errors as ModelStore::ResolveVersion and GetVersion.
absl::StatusOr<ExportedModel> ExportVersion(ModelStore& store, const std::string& serial,
                                            const VersionSelection& selection);

struct ImportedModel {
  ModelVersionInfo info;            // the new version here
  std::int64_t source_version = 0;  // its version where it was exported
};

// Stores an export file as the next version of `serial`, moving
// `set_alias` (unless empty) to it, recorded as done by `actor`.
// INVALID_ARGUMENT for a malformed serial or alias, or when the file's
// serial (or its model's) differs from `serial`; DATA_LOSS for a corrupt
// file (checksum, framing, or a model that does not decode);
// FAILED_PRECONDITION for an unknown format version; the registry's errors.
absl::StatusOr<ImportedModel> ImportExportFile(ModelStore& store, const std::string& serial,
                                               std::string_view file, const std::string& set_alias,
                                               const std::string& actor);

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_MODEL_TRANSFER_H_
