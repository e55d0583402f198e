#include "core/model/model_file.h"

#include <utility>

#include "absl/strings/str_cat.h"
#include "core/base/file_io.h"
#include "core/base/status_macros.h"
#include "core/model/model_codec.h"

namespace gyrocomp {
absl::StatusOr<ModelFile> DecodeModelFile(std::string_view bytes) {
  ModelFile out;
  if (bytes.substr(0, kModelCodecMagic.size()) == kModelCodecMagic) {
    GYRO_ASSIGN_OR_RETURN(out.model, DecodeModel(bytes));
    out.file.serial = out.model.serial;
    out.file.recipe = out.model.recipe;
    out.file.model_bytes = std::string(bytes);
    return out;
  }
  GYRO_ASSIGN_OR_RETURN(out.file, DecodeExportFile(bytes));
  absl::StatusOr<Model> model = DecodeModel(out.file.model_bytes);
  if (!model.ok()) {
    return absl::DataLossError(
        absl::StrCat("the export file's model does not decode: ", model.status().message()));
  }
  out.model = *std::move(model);
  return out;
}

absl::StatusOr<ModelFile> LoadModelFile(const std::string& path) {
  GYRO_ASSIGN_OR_RETURN(const std::string bytes, ReadFile(path));
  absl::StatusOr<ModelFile> file = DecodeModelFile(bytes);
  if (!file.ok()) {
    return absl::Status(file.status().code(),
                        absl::StrCat("'", path, "': ", file.status().message()));
  }
  return file;
}

absl::Status SaveModelFile(const std::string& path, const ExportedModel& file) {
  return WriteFileAtomically(path, EncodeExportFile(file));
}

ExportedModel OfflineModelFile(const Model& model, std::string report_json,
                               std::string data_fingerprint, absl::Time created_at) {
  ExportedModel out;
  out.serial = model.serial;
  out.recipe = model.recipe;
  out.report_json = std::move(report_json);
  out.data_fingerprint = std::move(data_fingerprint);
  out.created_at = created_at;
  out.model_bytes = EncodeModel(model);
  return out;
}

}  // namespace gyrocomp
