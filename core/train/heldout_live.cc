#include "core/train/heldout_live.h"

#include "core/live/evaluate.h"
#include "core/live/live_score.h"
#include "core/metrics/pooled.h"
#include "core/train/output_error_start.h"

namespace gyrocomp {

void SetModeTerms(const std::vector<const Eigen::VectorXd*>& member_coefficients, Model& model) {
  const std::size_t modes = model.hops.levels.size();
  model.mode_offset.assign(modes, 0.0);
  model.mode_slope.assign(modes, 0.0);
  if (!model.hops.enabled() || member_coefficients.empty()) return;
  const auto members = static_cast<double>(member_coefficients.size());
  for (std::size_t m = 0; m < modes; ++m) {
    const auto k = static_cast<Eigen::Index>(2 * m);
    for (const Eigen::VectorXd* c : member_coefficients) {
      model.mode_offset[m] += (*c)[k];
      model.mode_slope[m] += (*c)[k + 1];
    }
    model.mode_offset[m] /= members;
    model.mode_slope[m] /= members;
  }
}

std::vector<HeldOutRecordScore> LeaveOneOutLive(
    const Model& model, const std::vector<const std::vector<Eigen::VectorXd>*>& held_out_theta,
    const std::vector<const Record*>& raw, const std::vector<Record>& fallback,
    std::vector<ValidationTrace>* traces, std::vector<RecordTrace>* runs) {
  std::vector<HeldOutRecordScore> out;
  Model without = model;
  if (runs != nullptr) {
    runs->clear();
    without.confidence_scale = 1.0;  // the sigma is then the members' spread
  }
  std::vector<Eigen::VectorXd> coefficients(held_out_theta.size());
  std::vector<const Eigen::VectorXd*> pointers;
  for (const Eigen::VectorXd& c : coefficients) pointers.push_back(&c);
  const bool keep = traces != nullptr || runs != nullptr;
  for (std::size_t q = 0; q < raw.size(); ++q) {
    for (std::size_t m = 0; m < held_out_theta.size(); ++m) {
      coefficients[m] =
          SetOutputLayer((*held_out_theta[m])[q], model.anchored, without.ensemble[m]);
    }
    SetModeTerms(pointers, without);
    HeldOutRecordScore row{.name = raw[q]->name, .index = static_cast<int>(q)};
    std::vector<RecordTrace> ran;
    RecordScore s;
    if (absl::StatusOr<Evaluation> e = EvaluateModel(without, {*raw[q]}, {}, keep ? &ran : nullptr);
        e.ok()) {
      s = e->records.front().score;
      row.num_samples = s.num_samples;
    } else {
      const Record& r = fallback[q];
      LiveRun run = RunLive(without, r);
      s = ScoreLiveRun(without, r, run);
      row.num_samples = static_cast<long>(r.size());
      if (keep) {
        ran.push_back(
            RecordTrace{.t_s = r.t_s,
                        .bias_hz = r.bias_hz,
                        .compensated_bias_hz = std::move(run.compensation.compensated_bias_hz),
                        .predicted_drift_hz = std::move(run.compensation.predicted_drift_hz),
                        .drift_sigma_hz = std::move(run.drift_sigma_hz)});
      }
    }
    row.std_before_hz = s.std_before_hz;
    row.std_after_hz = s.std_after_hz;
    row.ratio = s.ratio;
    if (keep) {
      RecordTrace& t = ran.front();
      KeepValidationTrace(q, raw.size(), row.name, t.t_s, t.bias_hz, t.compensated_bias_hz,
                          t.predicted_drift_hz, s, traces);
      if (runs != nullptr) runs->push_back(std::move(t));
    }
    out.push_back(std::move(row));
  }
  return out;
}

double PooledHeldOutRatio(const std::vector<HeldOutRecordScore>& records) {
  PooledRatio pooled;
  for (const HeldOutRecordScore& r : records) {
    pooled.Add(r.std_before_hz, r.std_after_hz, static_cast<double>(r.num_samples) - 1.0);
  }
  return pooled.Ratio();
}

}  // namespace gyrocomp
