#include "server/rpc/proto_convert.h"

#include <map>

#include "absl/strings/str_join.h"
#include "absl/time/time.h"
#include "core/metrics/units.h"
#include "google/protobuf/util/time_util.h"

namespace gyrocomp {
namespace {

std::span<const double> View(const google::protobuf::RepeatedField<double>& field) {
  return {field.data(), static_cast<std::size_t>(field.size())};
}

void SetTime(absl::Time t, google::protobuf::Timestamp* out) {
  const std::int64_t us = absl::ToUnixMicros(t);
  *out = google::protobuf::util::TimeUtil::MicrosecondsToTimestamp(us);
}

void SetOptional(const std::optional<double>& value, google::protobuf::DoubleValue* out,
                 v1::RecordScore* parent, void (v1::RecordScore::*clear)()) {
  if (value.has_value()) {
    out->set_value(*value);
  } else {
    (parent->*clear)();
  }
}

void NoiseTermToProto(const NoiseTerm& t, v1::NoiseTerm* out) {
  out->set_identified(t.identified);
  out->set_value(t.value);
  out->set_relative_uncertainty(t.relative_uncertainty);
  out->set_tau_min_s(t.tau_min_s);
  out->set_tau_max_s(t.tau_max_s);
  out->set_num_points(t.num_points);
}

void NoiseToProto(const NoiseCoefficients& c, v1::NoiseCoefficients* out) {
  NoiseTermToProto(c.angle_random_walk, out->mutable_angle_random_walk());
  NoiseTermToProto(c.bias_instability, out->mutable_bias_instability());
  NoiseTermToProto(c.rate_random_walk, out->mutable_rate_random_walk());
  NoiseTermToProto(c.rate_ramp, out->mutable_rate_ramp());
}

void ScoreToProto(const ScoreFigures& s, const std::string& name, double sample_period_s,
                  v1::RecordScore* out) {
  out->set_name(name);
  out->set_num_samples(s.num_samples);
  out->set_sample_period_s(sample_period_s);
  out->set_std_before_hz(s.std_before_hz);
  out->set_std_after_hz(s.std_after_hz);
  out->set_ratio(s.ratio);
  out->set_num_steps(s.num_steps);
  out->set_step_rmse_hz(s.step_rmse_hz);
  SetOptional(s.stability_10s_before_hz, out->mutable_stability_10s_before_hz(), out,
              &v1::RecordScore::clear_stability_10s_before_hz);
  SetOptional(s.stability_10s_after_hz, out->mutable_stability_10s_after_hz(), out,
              &v1::RecordScore::clear_stability_10s_after_hz);
  SetOptional(s.stability_100s_before_hz, out->mutable_stability_100s_before_hz(), out,
              &v1::RecordScore::clear_stability_100s_before_hz);
  SetOptional(s.stability_100s_after_hz, out->mutable_stability_100s_after_hz(), out,
              &v1::RecordScore::clear_stability_100s_after_hz);
  // Before and after share taus; pair them by tau in increasing order.
  std::map<double, v1::AllanPoint> by_tau;
  for (const AllanPoint& p : s.adev_before) {
    v1::AllanPoint& q = by_tau[p.tau_s];
    q.set_tau_s(p.tau_s);
    q.set_adev_before_hz(p.adev_hz);
    q.set_num_terms(p.num_terms);
  }
  for (const AllanPoint& p : s.adev_after) {
    v1::AllanPoint& q = by_tau[p.tau_s];
    q.set_tau_s(p.tau_s);
    q.set_adev_after_hz(p.adev_hz);
    q.set_num_terms(p.num_terms);
  }
  for (auto& [tau, point] : by_tau) *out->add_allan() = std::move(point);
  NoiseToProto(s.noise_before, out->mutable_noise_before());
  NoiseToProto(s.noise_after, out->mutable_noise_after());
}

}  // namespace

SampleBatchView ViewBatch(const v1::SampleBatch& batch) {
  SampleBatchView v;
  v.record_index = batch.record_index();
  v.record_name = batch.record_name();
  v.t_s = View(batch.t_s());
  v.bias_hz = View(batch.bias_hz());
  v.intensity_v = View(batch.intensity_v());
  v.temperature_c = View(batch.temperature_c());
  v.current_ma = View(batch.current_ma());
  return v;
}

absl::StatusOr<VersionSelection> FromProto(const v1::VersionSelector& selector, bool has_selector) {
  if (!has_selector) return VersionSelection();
  switch (selector.selector_case()) {
    case v1::VersionSelector::kVersion:
      return VersionSelection::Version(selector.version());
    case v1::VersionSelector::kAlias:
      return VersionSelection::Alias(selector.alias());
    case v1::VersionSelector::kLatest:
      if (!selector.latest()) {
        return absl::InvalidArgumentError("selector.latest must be true when set");
      }
      return VersionSelection::Latest();
    case v1::VersionSelector::SELECTOR_NOT_SET:
      break;
  }
  return VersionSelection();
}

TrainingSpec FromProto(const v1::TrainSpec& spec, const std::string& actor) {
  TrainingSpec out;
  out.serial = spec.serial();
  out.recipe_name = spec.recipe();
  for (const auto& [key, value] : spec.recipe_options()) out.recipe_options[key] = value;
  out.station_id = spec.station_id();
  out.notes = spec.notes();
  out.set_alias = spec.set_alias();
  if (spec.parent_version() != 0) out.parent_version = spec.parent_version();
  out.actor = actor;
  out.sweep = spec.sweep();
  out.scale_factor_hz_per_deg_per_h = spec.scale_factor_hz_per_deg_per_h();
  out.arcsec_per_pulse = spec.arcsec_per_pulse();
  return out;
}

void ToProto(const TrainingJob::Snapshot& snapshot, v1::TrainProgress* out) {
  out->set_phase(snapshot.phase);
  out->set_restart(snapshot.progress.restart);
  out->set_epoch(snapshot.progress.epoch);
  out->set_train_rmse_hz(snapshot.progress.train_rmse_hz);
  out->set_validation_rmse_hz(snapshot.progress.validation_rmse_hz);
  out->set_elapsed_s(snapshot.elapsed_s);
}

void ToProto(const TrainingOutcome& outcome, v1::TrainResult* out) {
  const FitReport& r = outcome.report;
  out->set_serial(outcome.info.serial);
  out->set_version(outcome.info.version);
  for (int size : r.layer_sizes) out->add_layer_sizes(size);
  out->set_architecture(absl::StrJoin(r.layer_sizes, "x"));
  out->set_recipe(outcome.info.recipe);
  out->set_ensemble_size(r.ensemble_size);
  out->set_epochs(r.epochs);
  out->set_train_rmse_hz(r.train_rmse_hz);
  out->set_test_rmse_hz(r.validation_rmse_hz);
  out->set_heldout_ratio(r.validation_ratio);
  out->set_data_fingerprint(r.data_fingerprint);
  out->set_num_records(r.num_records);
  out->set_num_samples(r.num_samples);
  out->set_glitches_replaced(r.glitches_replaced);
  out->set_hops_found(r.hops_found);
  out->set_modes_tracked(r.modes_tracked);
  out->set_confidence_scale(r.confidence_scale);
  out->set_confidence_coverage(r.confidence_coverage);
  out->set_confidence_samples(r.confidence_samples);
  for (const CandidateScore& c : r.candidates) {
    v1::CandidateScore* row = out->add_candidates();
    row->set_recipe(c.recipe);
    row->set_heldout_ratio(c.heldout_ratio);
    row->set_selection_score(c.selection_score);
    row->set_worst_record_ratio(c.worst_record_ratio);
    row->set_rejected(c.rejected);
  }
  out->set_selected(r.selected);
  out->set_selection_reason(r.selection_reason);
  out->set_alias_set(outcome.alias_set);
  out->set_elapsed_s(outcome.elapsed_s);
  for (const SweepRow& row : outcome.sweep) {
    v1::SweepRow* r = out->add_sweep();
    for (int h : row.hidden) r->add_hidden(h);
    r->set_train_rmse_hz(row.train_rmse_hz);
    r->set_test_rmse_hz(row.test_rmse_hz);
    r->set_heldout_ratio(row.heldout_ratio);
  }
  out->set_sweep_picked(outcome.sweep_picked);
  if (outcome.training_score.has_value()) {
    const OverallScore& score = *outcome.training_score;
    v1::RecordScore* t = out->mutable_training_score();
    ScoreToProto(score, "training records", 0.0, t);
    t->set_scale_factor_hz_per_deg_per_h(outcome.scale_factor_hz_per_deg_per_h);
  }
}

void ToProto(const Evaluation& evaluation, double scale_factor_hz_per_deg_per_h,
             v1::EvaluateResponse* out) {
  for (const RecordEvaluation& r : evaluation.records) {
    v1::RecordScore* score = out->add_records();
    ScoreToProto(r.score, r.name, r.score.sample_period_s, score);
    score->set_scale_factor_hz_per_deg_per_h(scale_factor_hz_per_deg_per_h);
  }
  // Pooled over records: there is no single sample period.
  ScoreToProto(evaluation.overall, "overall", 0.0, out->mutable_overall());
  out->mutable_overall()->set_scale_factor_hz_per_deg_per_h(scale_factor_hz_per_deg_per_h);
}

void ToProto(const ModelVersionInfo& info, v1::ModelInfo* out) {
  out->set_serial(info.serial);
  out->set_version(info.version);
  out->set_recipe(info.recipe);
  out->set_report_json(info.report_json);
  out->set_data_fingerprint(info.data_fingerprint);
  out->set_station(info.station);
  out->set_notes(info.notes);
  out->set_parent_version(info.parent_version.value_or(0));
  SetTime(info.created_at, out->mutable_created_at());
  out->set_model_size_bytes(info.model_size_bytes);
}

void ToProto(const GyroInfo& info, v1::GyroSummary* out) {
  out->set_serial(info.serial);
  out->set_num_versions(info.num_versions);
  out->set_latest_version(info.latest_version);
  SetTime(info.created_at, out->mutable_created_at());
}

void ToProto(const AliasEvent& event, v1::AliasEvent* out) {
  out->set_id(event.id);
  out->set_serial(event.serial);
  out->set_alias(event.alias);
  out->set_from_version(event.from_version.value_or(0));
  out->set_to_version(event.to_version.value_or(0));
  out->set_actor(event.actor);
  SetTime(event.at, out->mutable_at());
}

void ToProto(const AliasInfo& info, v1::AliasInfo* out) {
  out->set_alias(info.alias);
  out->set_version(info.version);
  SetTime(info.updated_at, out->mutable_updated_at());
}

void ToProto(const ScaleFactorEvent& event, v1::ScaleFactorEvent* out) {
  out->set_id(event.id);
  out->set_serial(event.serial);
  out->set_from_hz_per_deg_per_h(event.from_hz_per_deg_per_h.value_or(0.0));
  out->set_to_hz_per_deg_per_h(event.to_hz_per_deg_per_h.value_or(0.0));
  out->set_actor(event.actor);
  SetTime(event.at, out->mutable_at());
}

void ToProto(const ShadowComparison& comparison, v1::ModelComparison* out) {
  const ComparisonSummary s = Summarize(comparison.sums, comparison.sample_period_s);
  out->set_primary_version(comparison.primary_version);
  out->set_shadow_version(comparison.shadow_version);
  out->set_sample_period_s(comparison.sample_period_s);
  out->set_samples(s.samples);
  out->set_primary_std_hz(s.primary_std_hz);
  out->set_shadow_std_hz(s.shadow_std_hz);
  out->set_std_ratio(s.std_ratio);
  out->set_primary_flagged(s.primary_flagged);
  out->set_shadow_flagged(s.shadow_flagged);
  for (const ComparisonPoint& p : s.allan) {
    v1::AllanComparisonPoint* a = out->add_allan();
    a->set_averaging_factor(p.averaging_factor);
    a->set_tau_s(p.tau_s);
    a->set_primary_adev_hz(p.primary_adev_hz);
    a->set_shadow_adev_hz(p.shadow_adev_hz);
    a->set_num_diffs(p.num_diffs);
  }
  SetTime(comparison.updated_at, out->mutable_updated_at());
}

absl::StatusOr<std::optional<double>> ScaleFactorFromProto(
    const v1::SetScaleFactorRequest& request) {
  if (request.clear()) {
    if (request.hz_per_deg_per_h() != 0.0 || request.arcsec_per_pulse() != 0.0) {
      return absl::InvalidArgumentError("clear and a scale factor value in one request; give one");
    }
    return std::optional<double>();
  }
  absl::StatusOr<std::optional<ScaleFactor>> scale =
      ScaleFactorFromEitherForm(request.hz_per_deg_per_h(), request.arcsec_per_pulse());
  if (!scale.ok()) return scale.status();
  if (!scale->has_value()) {
    return absl::InvalidArgumentError(
        "no scale factor given: set hz_per_deg_per_h or arcsec_per_pulse, or clear");
  }
  return std::optional<double>((*scale)->hz_per_deg_per_h());
}

PageRequest FromProto(const v1::PageRequest& page) {
  PageRequest out;
  out.page_size = page.page_size();
  out.page_token = page.page_token();
  return out;
}

void ToProto(const StreamAlarm& alarm, v1::DriftAlarm* out) {
  const DriftEvidence& e = alarm.event.evidence;
  out->set_id(alarm.id);
  out->set_at_unix_ms(alarm.at_unix_ms);
  out->set_serial(alarm.serial);
  out->set_version(alarm.version);
  out->set_peer(alarm.peer);
  out->set_raised(alarm.event.raised);
  out->set_window_start_t_s(e.window_start_t_s);
  out->set_window_end_t_s(e.window_end_t_s);
  out->set_blocks(e.blocks);
  out->set_gain(e.gain);
  out->set_gain_se(e.gain_se);
  out->set_z(e.z);
  out->set_tolerance(e.tolerance);
  out->set_threshold(e.threshold);
  out->set_excitation_hz(e.excitation_hz);
  out->set_residual_sigma_hz(e.residual_sigma_hz);
}

}  // namespace gyrocomp
