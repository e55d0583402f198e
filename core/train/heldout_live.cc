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
    std::vector<ValidationTrace>* traces) {
  std::vector<HeldOutRecordScore> out;
  Model without = model;
  std::vector<Eigen::VectorXd> coefficients(held_out_theta.size());
  std::vector<const Eigen::VectorXd*> pointers;
  for (const Eigen::VectorXd& c : coefficients) pointers.push_back(&c);
  for (std::size_t q = 0; q < raw.size(); ++q) {
    for (std::size_t m = 0; m < held_out_theta.size(); ++m) {
      coefficients[m] =
          SetOutputLayer((*held_out_theta[m])[q], model.anchored, without.ensemble[m]);
    }
    SetModeTerms(pointers, without);
    HeldOutRecordScore row{.name = raw[q]->name, .index = static_cast<int>(q)};
    std::vector<RecordTrace> ran;
    if (absl::StatusOr<Evaluation> e =
            EvaluateModel(without, {*raw[q]}, {}, traces != nullptr ? &ran : nullptr);
        e.ok()) {
      const RecordScore& s = e->records.front().score;
      row.num_samples = s.num_samples;
      row.std_before_hz = s.std_before_hz;
      row.std_after_hz = s.std_after_hz;
      row.ratio = s.ratio;
      if (!ran.empty()) {
        const RecordTrace& t = ran.front();
        KeepValidationTrace(q, raw.size(), row.name, t.t_s, t.bias_hz, t.compensated_bias_hz,
                            t.predicted_drift_hz, s, traces);
      }
    } else {
      const Record& r = fallback[q];
      const LiveRun run = RunLive(without, r);
      const RecordScore s = ScoreLiveRun(without, r, run);
      row.num_samples = static_cast<long>(r.size());
      row.std_before_hz = s.std_before_hz;
      row.std_after_hz = s.std_after_hz;
      row.ratio = s.ratio;
      KeepValidationTrace(q, raw.size(), row.name, r.t_s, r.bias_hz,
                          run.compensation.compensated_bias_hz, run.compensation.predicted_drift_hz,
                          s, traces);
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
