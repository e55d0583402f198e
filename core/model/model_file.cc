#include "core/model/model_file.h"

#include "absl/strings/str_cat.h"
#include "core/base/file_io.h"
#include "core/base/status_macros.h"
#include "core/model/model_codec.h"

namespace gyrocomp {

absl::StatusOr<Model> LoadModelFile(const std::string& path) {
  GYRO_ASSIGN_OR_RETURN(const std::string bytes, ReadFile(path));
  auto model = DecodeModel(bytes);
  if (!model.ok()) {
    return absl::Status(model.status().code(),
                        absl::StrCat("'", path, "': ", model.status().message()));
  }
  return model;
}

absl::Status SaveModelFile(const std::string& path, const Model& model) {
  return WriteFileAtomically(path, EncodeModel(model));
}

}  // namespace gyrocomp
