#ifndef GYROCOMP_CORE_MODEL_MODEL_FILE_H_
#define GYROCOMP_CORE_MODEL_MODEL_FILE_H_

#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/model/model.h"

namespace gyrocomp {

// A model file as written by `gyrocomp fit` (EncodeModel bytes). Load:
// ReadFile's errors (core/base/file_io.h), or DecodeModel's prefixed with
// the path. Save: WriteFileAtomically's errors.
absl::StatusOr<Model> LoadModelFile(const std::string& path);
absl::Status SaveModelFile(const std::string& path, const Model& model);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_MODEL_MODEL_FILE_H_
