#include "matlab/series_mat.h"

namespace gyrocomp::matlab {
namespace {

void Add(std::vector<double>& to, std::span<const double> from) {
  to.insert(to.end(), from.begin(), from.end());
}

std::vector<double> ToDoubles(const std::vector<std::int64_t>& v) {
  return std::vector<double>(v.begin(), v.end());
}

}  // namespace

void CompensatedSeries::Append(std::int64_t record_index, const std::string& record_name,
                               const Samples& s) {
  if (record_names_.empty() || record_index != last_record_index_) {
    record_names_.push_back(record_name);
    last_record_index_ = record_index;
  }
  record_.insert(record_.end(), s.t_s.size(), static_cast<double>(record_names_.size()));
  Add(t_s_, s.t_s);
  Add(bias_hz_, s.bias_hz);
  Add(intensity_v_, s.intensity_v);
  Add(temperature_c_, s.temperature_c);
  Add(current_ma_, s.current_ma);
  Add(compensated_bias_hz_, s.compensated_bias_hz);
  Add(predicted_drift_hz_, s.predicted_drift_hz);
  Add(drift_sigma_hz_, s.drift_sigma_hz);
  live_flags_.insert(live_flags_.end(), s.live_flags.begin(), s.live_flags.end());
  live_flags_.resize(t_s_.size(), 0.0);
}

MatValue CompensatedSeries::ToMat() const {
  std::vector<MatValue> names;
  for (const std::string& name : record_names_) names.push_back(MatValue::Text(name));
  MatValue s = MatValue::Struct()
                   .Set("record_names", MatValue::Cell(std::move(names)))
                   .Set("record", MatValue::Column(record_))
                   .Set("t_s", MatValue::Column(t_s_))
                   .Set("bias_hz", MatValue::Column(bias_hz_))
                   .Set("intensity_v", MatValue::Column(intensity_v_));
  if (!temperature_c_.empty()) s.Set("temperature_c", MatValue::Column(temperature_c_));
  if (!current_ma_.empty()) s.Set("current_ma", MatValue::Column(current_ma_));
  s.Set("compensated_bias_hz", MatValue::Column(compensated_bias_hz_))
      .Set("predicted_drift_hz", MatValue::Column(predicted_drift_hz_))
      .Set("live_flags", MatValue::Column(live_flags_));
  if (!drift_sigma_hz_.empty()) s.Set("drift_sigma_hz", MatValue::Column(drift_sigma_hz_));
  return s;
}

MatValue LiveRunSeriesToMat(const Record& record, const LiveRun& run) {
  CompensatedSeries series;
  series.Append(0, record.name,
                {.t_s = record.t_s,
                 .bias_hz = record.bias_hz,
                 .intensity_v = record.intensity_v,
                 .temperature_c = record.temperature_c,
                 .current_ma = record.current_ma,
                 .compensated_bias_hz = run.compensation.compensated_bias_hz,
                 .predicted_drift_hz = run.compensation.predicted_drift_hz,
                 .drift_sigma_hz = run.drift_sigma_hz,
                 .live_flags = run.flags});
  return series.ToMat();
}

MatValue LiveLogToMat(const LiveDecisionLog& log, const LiveOptions& options) {
  const SpikeGuardOptions& g = options.intensity;
  MatValue guard = MatValue::Struct()
                       .Set("max_hold", MatValue::Scalar(g.max_hold))
                       .Set("ramp_fraction", MatValue::Scalar(g.ramp_fraction))
                       .Set("threshold", MatValue::Scalar(g.threshold))
                       .Set("warm_up", MatValue::Scalar(g.warm_up))
                       .Set("scale_alpha", MatValue::Scalar(g.scale_alpha))
                       .Set("slope_alpha", MatValue::Scalar(g.slope_alpha))
                       .Set("min_scale", MatValue::Scalar(g.min_scale))
                       .Set("bridge_stuck", MatValue::Logical(g.bridge_stuck))
                       .Set("max_stuck", MatValue::Scalar(g.max_stuck));
  MatValue opts =
      MatValue::Struct()
          .Set("intensity", std::move(guard))
          .Set("gap_factor", MatValue::Scalar(options.gap_factor))
          .Set("bridge_gaps", MatValue::Logical(options.bridge_gaps))
          .Set("max_bridged_gap_s", MatValue::Scalar(options.max_bridged_gap_s))
          .Set("intensity_range_margin", MatValue::Scalar(options.intensity_range_margin));
  return MatValue::Struct()
      .Set("decided_intensity_v", MatValue::Column(log.decided_intensity_v))
      .Set("decided_through", MatValue::Column(ToDoubles(log.decided_through)))
      .Set("feature_restarts", MatValue::Column(ToDoubles(log.feature_restarts)))
      .Set("options", std::move(opts));
}

}  // namespace gyrocomp::matlab
