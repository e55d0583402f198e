#include "client/proto_convert.h"

#include <algorithm>
#include <optional>

#include "google/protobuf/timestamp.pb.h"
#include "google/protobuf/wrappers.pb.h"

namespace gyrocomp {
namespace {

absl::Time FromTimestamp(const google::protobuf::Timestamp& t) {
  return absl::FromUnixSeconds(t.seconds()) + absl::Nanoseconds(t.nanos());
}

template <typename Repeated>
std::vector<double> Doubles(const Repeated& values) {
  return std::vector<double>(values.begin(), values.end());
}

// An optional google.protobuf.DoubleValue field: nullopt when unset.
std::optional<double> OptionalDouble(bool has, const google::protobuf::DoubleValue& value) {
  if (!has) return std::nullopt;
  return value.value();
}

}  // namespace

void ToProto(const ModelSelector& selector, v1::VersionSelector* out) {
  switch (selector.kind()) {
    case ModelSelector::Kind::kVersion:
      out->set_version(selector.version());
      return;
    case ModelSelector::Kind::kLatest:
      out->set_latest(true);
      return;
    case ModelSelector::Kind::kAlias:
      out->set_alias(selector.alias());
      return;
  }
}

void ToProto(const TrainSpec& spec, v1::TrainSpec* out) {
  out->set_serial(spec.serial);
  out->set_recipe(spec.recipe);
  for (const auto& [key, value] : spec.recipe_options)
    (*out->mutable_recipe_options())[key] = value;
  out->set_station_id(spec.station_id);
  out->set_notes(spec.notes);
  out->set_set_alias(spec.set_alias);
  out->set_parent_version(spec.parent_version);
  out->set_scale_factor_hz_per_deg_per_h(spec.scale_factor_hz_per_deg_per_h);
  out->set_arcsec_per_pulse(spec.arcsec_per_pulse);
}

CompensatedBatch FromProto(const v1::CompensatedBatch& batch) {
  CompensatedBatch out;
  out.record_index = batch.record_index();
  out.t_s = Doubles(batch.t_s());
  out.compensated_bias_hz = Doubles(batch.compensated_bias_hz());
  out.predicted_drift_hz = Doubles(batch.predicted_drift_hz());
  out.flags.assign(batch.flags().begin(), batch.flags().end());
  out.drift_sigma_hz.assign(batch.drift_sigma_hz().begin(), batch.drift_sigma_hz().end());
  return out;
}

TrainProgress FromProto(const v1::TrainProgress& p) {
  TrainProgress out;
  out.phase = p.phase();
  out.restart = p.restart();
  out.epoch = p.epoch();
  out.train_rmse_hz = p.train_rmse_hz();
  out.validation_rmse_hz = p.validation_rmse_hz();
  out.elapsed_s = p.elapsed_s();
  return out;
}

TrainResult FromProto(const v1::TrainResult& r) {
  TrainResult out;
  out.serial = r.serial();
  out.version = r.version();
  out.layer_sizes.assign(r.layer_sizes().begin(), r.layer_sizes().end());
  out.architecture = r.architecture();
  out.recipe = r.recipe();
  out.ensemble_size = r.ensemble_size();
  out.epochs = r.epochs();
  out.train_rmse_hz = r.train_rmse_hz();
  out.test_rmse_hz = r.test_rmse_hz();
  out.heldout_ratio = r.heldout_ratio();
  for (const v1::SweepRow& row : r.sweep()) {
    SweepRow s;
    s.hidden.assign(row.hidden().begin(), row.hidden().end());
    s.train_rmse_hz = row.train_rmse_hz();
    s.test_rmse_hz = row.test_rmse_hz();
    s.heldout_ratio = row.heldout_ratio();
    out.sweep.push_back(std::move(s));
  }
  out.data_fingerprint = r.data_fingerprint();
  out.num_records = r.num_records();
  out.num_samples = r.num_samples();
  out.glitches_replaced = r.glitches_replaced();
  out.hops_found = r.hops_found();
  out.modes_tracked = r.modes_tracked();
  out.confidence_scale = r.confidence_scale();
  out.confidence_coverage = r.confidence_coverage();
  out.confidence_samples = r.confidence_samples();
  out.alias_set = r.alias_set();
  out.elapsed_s = r.elapsed_s();
  for (const v1::CandidateScore& c : r.candidates()) {
    out.candidates.push_back({.recipe = c.recipe(),
                              .heldout_ratio = c.heldout_ratio(),
                              .selection_score = c.selection_score(),
                              .worst_record_ratio = c.worst_record_ratio(),
                              .rejected = c.rejected()});
  }
  out.selected = r.selected();
  out.selection_reason = r.selection_reason();
  if (r.has_training_score()) out.training_score = FromProto(r.training_score());
  return out;
}

NoiseTerm FromProto(const v1::NoiseTerm& t) {
  NoiseTerm out;
  out.identified = t.identified();
  out.value = t.value();
  out.relative_uncertainty = t.relative_uncertainty();
  out.tau_min_s = t.tau_min_s();
  out.tau_max_s = t.tau_max_s();
  out.num_points = t.num_points();
  return out;
}

NoiseCoefficients FromProto(const v1::NoiseCoefficients& c) {
  NoiseCoefficients out;
  out.angle_random_walk = FromProto(c.angle_random_walk());
  out.bias_instability = FromProto(c.bias_instability());
  out.rate_random_walk = FromProto(c.rate_random_walk());
  out.rate_ramp = FromProto(c.rate_ramp());
  return out;
}

EvaluatedRecord FromProto(const v1::RecordScore& s) {
  EvaluatedRecord out;
  out.name = s.name();
  out.num_samples = s.num_samples();
  out.sample_period_s = s.sample_period_s();
  out.std_before_hz = s.std_before_hz();
  out.std_after_hz = s.std_after_hz();
  out.ratio = s.ratio();
  out.num_steps = s.num_steps();
  out.step_rmse_hz = s.step_rmse_hz();
  out.stability_10s_before_hz =
      OptionalDouble(s.has_stability_10s_before_hz(), s.stability_10s_before_hz());
  out.stability_10s_after_hz =
      OptionalDouble(s.has_stability_10s_after_hz(), s.stability_10s_after_hz());
  out.stability_100s_before_hz =
      OptionalDouble(s.has_stability_100s_before_hz(), s.stability_100s_before_hz());
  out.stability_100s_after_hz =
      OptionalDouble(s.has_stability_100s_after_hz(), s.stability_100s_after_hz());
  for (const v1::AllanPoint& p : s.allan()) {
    out.allan.push_back({p.tau_s(), p.adev_before_hz(), p.adev_after_hz(), p.num_terms()});
  }
  out.noise_before = FromProto(s.noise_before());
  out.noise_after = FromProto(s.noise_after());
  out.scale_factor_hz_per_deg_per_h = s.scale_factor_hz_per_deg_per_h();
  return out;
}

ScaleFactorChange FromProto(const v1::ScaleFactorEvent& e) {
  ScaleFactorChange out;
  out.id = e.id();
  out.serial = e.serial();
  out.from_hz_per_deg_per_h = e.from_hz_per_deg_per_h();
  out.to_hz_per_deg_per_h = e.to_hz_per_deg_per_h();
  out.actor = e.actor();
  out.at = FromTimestamp(e.at());
  return out;
}

ModelComparison FromProto(const v1::ModelComparison& c) {
  ModelComparison out;
  out.primary_version = c.primary_version();
  out.shadow_version = c.shadow_version();
  out.sample_period_s = c.sample_period_s();
  out.summary.samples = c.samples();
  out.summary.primary_std_hz = c.primary_std_hz();
  out.summary.shadow_std_hz = c.shadow_std_hz();
  out.summary.std_ratio = c.std_ratio();
  out.summary.primary_flagged = c.primary_flagged();
  out.summary.shadow_flagged = c.shadow_flagged();
  for (const v1::AllanComparisonPoint& a : c.allan()) {
    out.summary.allan.push_back({.averaging_factor = a.averaging_factor(),
                                 .tau_s = a.tau_s(),
                                 .primary_adev_hz = a.primary_adev_hz(),
                                 .shadow_adev_hz = a.shadow_adev_hz(),
                                 .num_diffs = a.num_diffs()});
  }
  out.updated_at = FromTimestamp(c.updated_at());
  return out;
}

EvaluateResult FromProto(const v1::EvaluateResponse& r) {
  EvaluateResult out;
  out.serial = r.serial();
  out.version = r.version();
  for (const v1::RecordScore& s : r.records()) out.records.push_back(FromProto(s));
  out.overall = FromProto(r.overall());
  return out;
}

ModelInfo FromProto(const v1::ModelInfo& m) {
  ModelInfo out;
  out.serial = m.serial();
  out.version = m.version();
  out.recipe = m.recipe();
  out.report_json = m.report_json();
  out.data_fingerprint = m.data_fingerprint();
  out.station = m.station();
  out.notes = m.notes();
  out.parent_version = m.parent_version();
  out.created_at = FromTimestamp(m.created_at());
  out.model_size_bytes = m.model_size_bytes();
  return out;
}

GyroSummary FromProto(const v1::GyroSummary& g) {
  GyroSummary out;
  out.serial = g.serial();
  out.num_versions = g.num_versions();
  out.latest_version = g.latest_version();
  out.created_at = FromTimestamp(g.created_at());
  return out;
}

AliasBinding FromProto(const v1::AliasInfo& a) {
  return {a.alias(), a.version(), FromTimestamp(a.updated_at())};
}

AliasMove FromProto(const v1::AliasEvent& e) {
  AliasMove out;
  out.id = e.id();
  out.serial = e.serial();
  out.alias = e.alias();
  out.from_version = e.from_version();
  out.to_version = e.to_version();
  out.actor = e.actor();
  out.at = FromTimestamp(e.at());
  return out;
}

}  // namespace gyrocomp
