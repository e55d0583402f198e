#include "core/live/live_score.h"

#include <memory>

namespace gyrocomp {

LiveRun RunLive(const Model& model, const Record& record, const LiveOptions& options,
                LiveDecisionLog* log) {
  const std::size_t n = record.size();
  LiveRun run;
  run.compensation.compensated_bias_hz.resize(n);
  run.compensation.predicted_drift_hz.resize(n);
  run.flags.resize(n);
  if (model.has_confidence()) run.drift_sigma_hz.resize(n);
  // Non-owning pointer: the caller's model outlives this call.
  LiveCompensator live(std::shared_ptr<const Model>(std::shared_ptr<const Model>(), &model),
                       options);
  live.set_decision_log(log);
  live.StepBatch(record.t_s, record.bias_hz, record.intensity_v,
                 run.compensation.compensated_bias_hz, run.compensation.predicted_drift_hz,
                 run.flags, run.drift_sigma_hz);
  run.counts = live.record_counts();
  return run;
}

SpikeGuardOptions ScoringGuardOptions() {
  SpikeGuardOptions o;
  o.bridge_stuck = false;
  return o;
}

ScoringSeries DeglitchForScoring(const std::vector<double>& bias_hz,
                                 const std::vector<double>& compensated_bias_hz) {
  const std::size_t n = compensated_bias_hz.size();
  ScoringSeries out;
  out.bias_hz.resize(n);
  out.compensated_bias_hz.resize(n);
  SpikeGuard guard(ScoringGuardOptions());
  std::vector<double> decided(static_cast<std::size_t>(guard.max_emit()));
  std::size_t next = 0;  // first sample not yet decided
  auto take = [&](int count) {
    for (int k = 0; k < count; ++k, ++next) out.compensated_bias_hz[next] = decided[k];
  };
  for (std::size_t t = 0; t < n; ++t) {
    SpikeGuard::Decision decision;
    take(guard.Push(compensated_bias_hz[t], decided.data(), &decision));
  }
  take(guard.Flush(decided.data()));
  for (std::size_t t = 0; t < n; ++t) {
    const double delta = compensated_bias_hz[t] - out.compensated_bias_hz[t];
    out.bias_hz[t] = bias_hz[t] - delta;
  }
  out.bias_replaced = guard.glitch_samples();
  return out;
}

RecordScore ScoreLiveRun(const Model& model, const Record& record, const LiveRun& run,
                         std::int64_t* bias_replaced) {
  const ScoringSeries s = DeglitchForScoring(record.bias_hz, run.compensation.compensated_bias_hz);
  if (bias_replaced != nullptr) *bias_replaced = s.bias_replaced;
  return ScoreCompensation(record.t_s, s.bias_hz, s.compensated_bias_hz, model.sample_period_s);
}

}  // namespace gyrocomp
