#include "server/engine/model_transfer.h"

#include <utility>

#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"
#include "core/model/model_file.h"

namespace gyrocomp {
namespace {

absl::Status SerialMismatch(absl::string_view what, const std::string& found,
                            const std::string& serial) {
  return absl::InvalidArgumentError(absl::StrCat(what, " \"", absl::CHexEscape(found), "\", not \"",
                                                 absl::CHexEscape(serial), "\""));
}

}  // namespace

absl::StatusOr<ExportedModel> ExportVersion(ModelStore& store, const std::string& serial,
                                            const VersionSelection& selection) {
  std::string resolved_from;
  absl::StatusOr<std::int64_t> version = store.ResolveVersion(serial, selection, &resolved_from);
  if (!version.ok()) return version.status();
  absl::StatusOr<StoredModel> stored = store.GetVersion(serial, *version, true);
  if (!stored.ok()) return stored.status();
  ExportedModel out;
  out.serial = stored->info.serial;
  out.version = stored->info.version;
  out.recipe = stored->info.recipe;
  out.report_json = stored->info.report_json;
  out.data_fingerprint = stored->info.data_fingerprint;
  out.station = stored->info.station;
  out.notes = stored->info.notes;
  out.parent_version = stored->info.parent_version;
  out.created_at = stored->info.created_at;
  absl::StatusOr<std::optional<double>> scale = store.registry().GetScaleFactor(serial);
  if (!scale.ok()) return scale.status();
  out.scale_factor_hz_per_deg_per_h = *scale;
  out.model_bytes = std::move(stored->model_bytes);
  return out;
}

absl::StatusOr<ImportedModel> ImportExportFile(ModelStore& store, const std::string& serial,
                                               std::string_view file, const std::string& set_alias,
                                               const std::string& actor) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  if (!set_alias.empty()) {
    if (absl::Status s = ValidateAlias(set_alias); !s.ok()) return s;
  }
  absl::StatusOr<ModelFile> decoded = DecodeModelFile(file);
  if (!decoded.ok()) return decoded.status();
  ExportedModel* exported = &decoded->file;
  if (exported->serial != serial) {
    return SerialMismatch("the model file holds a model of serial", exported->serial, serial);
  }
  if (decoded->model.serial != serial) {
    return SerialMismatch("the model file's model belongs to serial", decoded->model.serial,
                          serial);
  }
  NewModelVersion version;
  version.serial = serial;
  version.model_bytes = std::move(exported->model_bytes);
  version.recipe = exported->recipe;
  version.report_json = exported->report_json;
  version.data_fingerprint = exported->data_fingerprint;
  version.station = exported->station;
  version.notes = exported->notes;
  version.set_scale_factor_hz_per_deg_per_h = exported->scale_factor_hz_per_deg_per_h;
  if (!set_alias.empty()) version.set_alias = set_alias;
  version.actor = actor;
  absl::StatusOr<ModelVersionInfo> info = store.PutVersion(version);
  if (!info.ok()) return info.status();
  return ImportedModel{*std::move(info), exported->version};
}

}  // namespace gyrocomp
