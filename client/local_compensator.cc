#include "client/local_compensator.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "core/model/model_codec.h"
#include "server/export/export_file.h"

namespace gyrocomp {
namespace {

absl::StatusOr<std::string> ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    const std::string what =
        absl::StrCat("cannot open '", path, "': ", std::strerror(err));
    if (err == ENOENT) return absl::NotFoundError(what);
    if (err == EACCES) return absl::PermissionDeniedError(what);
    return absl::UnavailableError(what);
  }
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad())
    return absl::DataLossError(absl::StrCat("error reading '", path, "'"));
  return bytes.str();
}

std::string Label(std::int64_t index, const std::string& name) {
  if (name.empty()) return absl::StrCat("record ", index);
  return absl::StrCat("record ", index, " ('", name, "')");
}

}  // namespace

absl::StatusOr<LocalCompensator> LocalCompensator::LoadExportFile(
    const std::string& path) {
  absl::StatusOr<std::string> bytes = ReadFile(path);
  if (!bytes.ok()) return bytes.status();
  absl::StatusOr<LocalCompensator> loaded = FromExportFile(*bytes);
  if (!loaded.ok()) {
    return absl::Status(
        loaded.status().code(),
        absl::StrCat("'", path, "': ", loaded.status().message()));
  }
  return loaded;
}

absl::StatusOr<LocalCompensator> LocalCompensator::FromExportFile(
    std::string_view file_bytes) {
  absl::StatusOr<ExportedModel> exported = DecodeExportFile(file_bytes);
  if (!exported.ok()) return exported.status();
  ModelInfo info;
  info.serial = exported->serial;
  info.version = exported->version;
  info.recipe = exported->recipe;
  info.report_json = exported->report_json;
  info.data_fingerprint = exported->data_fingerprint;
  info.station = exported->station;
  info.notes = exported->notes;
  info.parent_version = exported->parent_version.value_or(0);
  info.created_at = exported->created_at;
  info.model_size_bytes =
      static_cast<std::int64_t>(exported->model_bytes.size());
  info.scale_factor_hz_per_deg_per_h =
      exported->scale_factor_hz_per_deg_per_h.value_or(0.0);
  return FromModelBytes(exported->model_bytes, std::move(info));
}

absl::StatusOr<LocalCompensator> LocalCompensator::FromModelBytes(
    std::string_view model_bytes, ModelInfo info) {
  absl::StatusOr<Model> model = DecodeModel(model_bytes);
  if (!model.ok()) return model.status();
  if (info.serial.empty()) info.serial = model->serial;
  if (info.recipe.empty()) info.recipe = model->recipe;
  info.model_size_bytes = static_cast<std::int64_t>(model_bytes.size());
  return LocalCompensator(std::make_shared<const Model>(*std::move(model)),
                          std::move(info));
}

absl::StatusOr<Compensation> LocalCompensator::CompensateRecord(
    const Record& record) const {
  absl::Status valid = ValidateRecord(record);
  if (!valid.ok()) return valid;
  return gyrocomp::CompensateRecord(*model_, record);
}

void LocalCompensator::Stream::StartRecord() { compensator_.StartRecord(); }

absl::Status LocalCompensator::Stream::Check(const SampleBatch& batch) const {
  const std::int64_t index = batch.record_index;
  const bool starts = index == record_index_ + 1;
  if (!starts && index != record_index_) {
    return absl::InvalidArgumentError(absl::StrCat(
        "batch has record_index ", index, " but the stream is at record ",
        record_index_ < 0 ? 0 : record_index_,
        record_index_ < 0 ? "" : " (or the next one)"));
  }
  const std::string label =
      Label(index, starts ? batch.record_name : record_name_);
  const std::int64_t first = starts ? 0 : record_samples_;
  const std::size_t n = batch.t_s.size();
  if (n == 0)
    return absl::InvalidArgumentError(absl::StrCat(label, ": empty batch"));
  if (batch.bias_hz.size() != n || batch.intensity_v.size() != n ||
      (!batch.temperature_c.empty() && batch.temperature_c.size() != n) ||
      (!batch.current_ma.empty() && batch.current_ma.size() != n)) {
    return absl::InvalidArgumentError(absl::StrCat(
        label, ", sample ", first, ": batch columns differ in length (t_s ", n,
        ", bias_hz ", batch.bias_hz.size(), ", intensity_v ",
        batch.intensity_v.size(), ")"));
  }
  double last_t = starts ? -INFINITY : last_t_s_;
  for (std::size_t i = 0; i < n; ++i) {
    const auto sample = first + static_cast<std::int64_t>(i);
    struct Channel {
      const char* name;
      const std::vector<double>* values;
    };
    for (const Channel& c :
         {Channel{"t_s", &batch.t_s}, Channel{"bias_hz", &batch.bias_hz},
          Channel{"intensity_v", &batch.intensity_v},
          Channel{"temperature_c", &batch.temperature_c},
          Channel{"current_ma", &batch.current_ma}}) {
      if (c.values->empty()) continue;
      const double v = (*c.values)[i];
      if (!std::isfinite(v)) {
        return absl::InvalidArgumentError(
            absl::StrCat(label, ", sample ", sample, ": ", c.name, " is ",
                         std::isnan(v) ? "NaN" : "infinite"));
      }
    }
    if (!(batch.t_s[i] > last_t)) {
      return absl::InvalidArgumentError(
          absl::StrCat(label, ", sample ", sample, ": t_s ", batch.t_s[i],
                       " does not increase (previous ", last_t, ")"));
    }
    last_t = batch.t_s[i];
  }
  return absl::OkStatus();
}

absl::Status LocalCompensator::Stream::Process(const SampleBatch& batch,
                                               CompensatedBatch* out) {
  absl::Status valid = Check(batch);
  if (!valid.ok()) return valid;
  if (static_cast<std::int64_t>(batch.record_index) != record_index_) {
    record_index_ = batch.record_index;
    record_samples_ = 0;
    record_name_ = batch.record_name;
    compensator_.StartRecord();
  }
  const std::size_t n = batch.size();
  out->record_index = batch.record_index;
  out->t_s.assign(batch.t_s.begin(), batch.t_s.end());
  out->compensated_bias_hz.resize(n);
  out->predicted_drift_hz.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const StreamingCompensator::Output o =
        compensator_.Step(batch.bias_hz[i], batch.intensity_v[i]);
    out->compensated_bias_hz[i] = o.compensated_bias_hz;
    out->predicted_drift_hz[i] = o.predicted_drift_hz;
  }
  record_samples_ += static_cast<std::int64_t>(n);
  last_t_s_ = batch.t_s.back();
  return absl::OkStatus();
}

absl::StatusOr<CompensatedBatch> LocalCompensator::Stream::Process(
    const SampleBatch& batch) {
  CompensatedBatch out;
  absl::Status s = Process(batch, &out);
  if (!s.ok()) return s;
  return out;
}

}  // namespace gyrocomp
