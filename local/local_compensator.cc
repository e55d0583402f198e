#include "local/local_compensator.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "core/data/sample_channels.h"
#include "core/live/live_score.h"
#include "core/model/model_codec.h"
#include "core/model/model_file.h"

namespace gyrocomp {

namespace {

// The metadata a model file carries, as the registry's ModelInfo.
ModelInfo InfoOf(const ExportedModel& file) {
  ModelInfo info;
  info.serial = file.serial;
  info.version = file.version;
  info.recipe = file.recipe;
  info.report_json = file.report_json;
  info.data_fingerprint = file.data_fingerprint;
  info.station = file.station;
  info.notes = file.notes;
  info.parent_version = file.parent_version.value_or(0);
  info.created_at = file.created_at;
  info.model_size_bytes = static_cast<std::int64_t>(file.model_bytes.size());
  info.scale_factor_hz_per_deg_per_h = file.scale_factor_hz_per_deg_per_h.value_or(0.0);
  return info;
}

}  // namespace

absl::StatusOr<LocalCompensator> LocalCompensator::LoadExportFile(const std::string& path) {
  absl::StatusOr<ModelFile> loaded = LoadModelFile(path);
  if (!loaded.ok()) return loaded.status();
  ModelInfo info = InfoOf(loaded->file);
  return LocalCompensator(std::make_shared<const Model>(std::move(loaded->model)), std::move(info));
}

absl::StatusOr<LocalCompensator> LocalCompensator::FromExportFile(std::string_view file_bytes) {
  absl::StatusOr<ModelFile> decoded = DecodeModelFile(file_bytes);
  if (!decoded.ok()) return decoded.status();
  ModelInfo info = InfoOf(decoded->file);
  return LocalCompensator(std::make_shared<const Model>(std::move(decoded->model)),
                          std::move(info));
}

absl::StatusOr<LocalCompensator> LocalCompensator::FromModelBytes(std::string_view model_bytes,
                                                                  ModelInfo info) {
  absl::StatusOr<Model> model = DecodeModel(model_bytes);
  if (!model.ok()) return model.status();
  if (info.serial.empty()) info.serial = model->serial;
  if (info.recipe.empty()) info.recipe = model->recipe;
  info.model_size_bytes = static_cast<std::int64_t>(model_bytes.size());
  return LocalCompensator(std::make_shared<const Model>(*std::move(model)), std::move(info));
}

absl::StatusOr<Compensation> LocalCompensator::CompensateRecord(const Record& record) const {
  absl::Status valid = ValidateRecord(record);
  if (!valid.ok()) return valid;
  return RunLive(*model_, record).compensation;
}

namespace {

LiveOptions StreamOptions(bool allow_period_mismatch) {
  LiveOptions o;
  o.bridge_gaps = !allow_period_mismatch;
  return o;
}

PeriodCheck ModelPeriod(const Model& model, bool allow_period_mismatch) {
  PeriodCheck p;
  p.model_period_s = model.sample_period_s;
  p.allow_mismatch = allow_period_mismatch;
  p.model_label = absl::StrCat("model ", model.serial);
  return p;
}

}  // namespace

LocalCompensator::Stream::Stream(std::shared_ptr<const Model> model, bool allow_period_mismatch)
    : live_(std::make_unique<LiveCompensator>(model, StreamOptions(allow_period_mismatch))),
      cursor_(ModelPeriod(*model, allow_period_mismatch)) {}

void LocalCompensator::Stream::StartRecord() { live_->StartRecord(); }

StreamingCompensator::Output LocalCompensator::Stream::Step(double t_s, double bias_hz,
                                                            double intensity_v,
                                                            std::uint32_t* flags,
                                                            double* drift_sigma_hz) {
  StreamingCompensator::Output o;
  std::uint32_t f = 0;
  double sigma = 0.0;
  live_->StepBatch({&t_s, 1}, {&bias_hz, 1}, {&intensity_v, 1}, {&o.compensated_bias_hz, 1},
                   {&o.predicted_drift_hz, 1}, {&f, 1}, {&sigma, 1});
  if (flags != nullptr) *flags = f;
  if (drift_sigma_hz != nullptr) *drift_sigma_hz = sigma;
  return o;
}

absl::Status LocalCompensator::Stream::Process(const SampleBatch& batch, CompensatedBatch* out) {
  BatchView view;
  view.record_index = batch.record_index;
  view.record_name = batch.record_name;
  CopySampleChannels(batch, view);
  RecordCursor::Step step;
  if (absl::Status s = cursor_.Accept(view, &step); !s.ok()) return s;
  if (step.starts_record) live_->StartRecord();
  record_index_ = batch.record_index;
  const std::size_t n = batch.size();
  out->record_index = batch.record_index;
  out->t_s.assign(batch.t_s.begin(), batch.t_s.end());
  out->compensated_bias_hz.resize(n);
  out->predicted_drift_hz.resize(n);
  out->flags.resize(n);
  out->drift_sigma_hz.resize(live_->model().has_confidence() ? n : 0);
  live_->StepBatch(batch.t_s, batch.bias_hz, batch.intensity_v, out->compensated_bias_hz,
                   out->predicted_drift_hz, out->flags, out->drift_sigma_hz);
  return absl::OkStatus();
}

absl::StatusOr<CompensatedBatch> LocalCompensator::Stream::Process(const SampleBatch& batch) {
  CompensatedBatch out;
  absl::Status s = Process(batch, &out);
  if (!s.ok()) return s;
  return out;
}

}  // namespace gyrocomp
