#ifndef GYROCOMP_CORE_MODEL_MODEL_FILE_H_
#define GYROCOMP_CORE_MODEL_MODEL_FILE_H_

#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/model/model.h"

namespace gyrocomp {

// Whole-file helpers. ReadFileBytes: NOT_FOUND when the file cannot be
// opened. WriteFileAtomically writes "<path>.tmp" then renames it over
// `path`, so a reader never sees half a file.
absl::StatusOr<std::string> ReadFileBytes(const std::string& path);
absl::Status WriteFileAtomically(const std::string& path, const std::string& bytes);

// A model file as written by `gyrocomp fit` (EncodeModel bytes).
// Errors of DecodeModel are prefixed with the path.
absl::StatusOr<Model> LoadModelFile(const std::string& path);
absl::Status SaveModelFile(const std::string& path, const Model& model);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_MODEL_MODEL_FILE_H_
