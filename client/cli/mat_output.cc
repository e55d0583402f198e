#include "client/cli/mat_output.h"

#include "absl/time/time.h"
#include "core/base/status_macros.h"
#include "core/model/model_file.h"
#include "matlab/json_mat.h"
#include "matlab/mat_file.h"
#include "matlab/model_mat.h"
#include "version/version.h"

namespace gyrocomp::cli {

using matlab::MatValue;

void AddFormatOption(CLI::App* cmd, std::string* format, const std::vector<std::string>& choices,
                     const std::string& help) {
  *format = choices.front();
  cmd->add_option("--format", *format, help)->check(CLI::IsMember(choices))->capture_default_str();
}

absl::Status WriteVerbMat(const std::string& path, const std::string& verb,
                          const MatValue& variables) {
  MatValue file = MatValue::Struct().Set(
      "gyrocomp", MatValue::Struct()
                      .Set("file_format", MatValue::Text("gyrocomp-mat"))
                      .Set("file_version", MatValue::Scalar(1))
                      .Set("verb", MatValue::Text(verb))
                      .Set("program_version", MatValue::Text(ProjectVersion())));
  for (const auto& [name, value] : variables.fields) file.Set(name, value);
  return matlab::WriteMatFile(path, file);
}

absl::Status CheckMatOut(const std::string& format, const std::string& out) {
  if ((format == "mat") == !out.empty()) return absl::OkStatus();
  return absl::InvalidArgumentError("--format mat writes the file --out names; give both");
}

absl::Status WriteJsonMat(const std::string& path, const std::string& verb,
                          const std::string& variable, const nlohmann::json& document) {
  return WriteVerbMat(path, verb, MatValue::Struct().Set(variable, matlab::JsonToMat(document)));
}

absl::StatusOr<MatValue> ExportFileMat(const std::string& file_bytes) {
  GYRO_ASSIGN_OR_RETURN(ModelFile decoded, DecodeModelFile(file_bytes));
  const ExportedModel& exported = decoded.file;
  const Model& model = decoded.model;
  const nlohmann::json report = nlohmann::json::parse(exported.report_json, nullptr, false);
  MatValue registry =
      MatValue::Struct()
          .Set("serial", MatValue::Text(exported.serial))
          .Set("version", MatValue::Scalar(static_cast<double>(exported.version)))
          .Set("recipe", MatValue::Text(exported.recipe))
          .Set("created_at", MatValue::Text(absl::FormatTime(absl::RFC3339_sec, exported.created_at,
                                                             absl::UTCTimeZone())))
          .Set("data_fingerprint", MatValue::Text(exported.data_fingerprint))
          .Set("station", MatValue::Text(exported.station))
          .Set("notes", MatValue::Text(exported.notes))
          .Set("parent_version",
               exported.parent_version
                   ? MatValue::Scalar(static_cast<double>(*exported.parent_version))
                   : MatValue::Empty())
          .Set("scale_factor_hz_per_deg_per_h",
               exported.scale_factor_hz_per_deg_per_h
                   ? MatValue::Scalar(*exported.scale_factor_hz_per_deg_per_h)
                   : MatValue::Empty())
          .Set("report", report.is_discarded() ? MatValue::Text(exported.report_json)
                                               : matlab::JsonToMat(report));
  return MatValue::Struct().Set("model", matlab::ModelToMat(model)).Set("registry", registry);
}

}  // namespace gyrocomp::cli
