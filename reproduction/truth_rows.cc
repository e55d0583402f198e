#include "reproduction/truth_rows.h"

#include <cmath>
#include <iterator>
#include <string>

#include "core/base/status_macros.h"
#include "core/live/live_compensator.h"
#include "core/live/live_score.h"
#include "core/live/spike_guard.h"
#include "core/metrics/score.h"
#include "sim/gyro_physics.h"
#include "sim/known_law.h"

namespace gyrocomp {
namespace {

constexpr std::size_t kNumSmoothing = std::size(kBoundSmoothingS);

// The intensity as the live path's guard leaves it, aligned by sample.
std::vector<double> Guarded(const std::vector<double>& intensity_v) {
  SpikeGuard guard(LiveOptions{}.intensity);
  std::vector<double> buffer(static_cast<std::size_t>(guard.max_emit()));
  std::vector<double> out;
  out.reserve(intensity_v.size());
  SpikeGuard::Decision decision;
  for (const double x : intensity_v) {
    const int k = guard.Push(x, buffer.data(), &decision);
    out.insert(out.end(), buffer.begin(), buffer.begin() + k);
  }
  const int k = guard.Flush(buffer.data());
  out.insert(out.end(), buffer.begin(), buffer.begin() + k);
  return out;
}

// The bound's intensity: guarded, de-hopped, averaged with tau_s, re-hopped.
std::vector<double> Smoothed(const sim::GyroPhysics& physics, const sim::GroundTruth& truth,
                             const Record& raw, const std::vector<double>& guarded, double tau_s) {
  const double i0 = physics.params().intensity_nominal_v;
  std::vector<double> out(guarded.size());
  double mean_u = 0.0;
  for (std::size_t n = 0; n < guarded.size(); ++n) {
    sim::PhysicsInputs in;
    in.mode = truth.mode[n];
    in.hop_scale = truth.hop_scale[n];
    const double offset = physics.VisitMode(in).intensity_offset_rel;
    const double u = guarded[n] / i0 - 1.0 - offset;
    if (n == 0 || tau_s <= 0.0) {
      mean_u = u;
    } else {
      mean_u += -std::expm1(-(raw.t_s[n] - raw.t_s[n - 1]) / tau_s) * (u - mean_u);
    }
    out[n] = i0 * (1.0 + mean_u + offset);
  }
  return out;
}

RecordScore Score(const Record& raw, const std::vector<double>& drift_hz) {
  std::vector<double> compensated(raw.size());
  for (std::size_t t = 0; t < compensated.size(); ++t) {
    compensated[t] = raw.bias_hz[t] - drift_hz[t];
  }
  const ScoringSeries scored = DeglitchForScoring(raw.bias_hz, compensated);
  return ScoreCompensation(raw.t_s, scored.bias_hz, scored.compensated_bias_hz, 0.0);
}

void Fill(const std::vector<std::vector<RecordScore>>& per_serial, ReproductionRow& row) {
  std::vector<RecordScore> all;
  for (const std::vector<RecordScore>& s : per_serial) {
    row.serial_ratios.push_back(AggregateScores(s).ratio);
    all.insert(all.end(), s.begin(), s.end());
  }
  const OverallScore pooled = AggregateScores(all);
  row.std_before_hz = pooled.std_before_hz;
  row.std_after_hz = pooled.std_after_hz;
  row.ratio = pooled.ratio;
  row.step_rmse_hz = pooled.step_rmse_hz;
}

}  // namespace

absl::StatusOr<TruthRows> ComputeTruthRows(const ReproductionOptions& options,
                                           const Experiment& experiment) {
  TruthRows rows;
  for (ReproductionRow* row : {&rows.oracle, &rows.bound}) {
    row->experiment = experiment.name;
    row->scenario = experiment.scenario;
  }
  rows.oracle.recipe = "oracle";
  rows.bound.recipe = "bound";
  std::vector<std::vector<RecordScore>> oracle(options.serials.size());
  // bound[tau][serial]
  std::vector<std::vector<std::vector<RecordScore>>> bound(
      kNumSmoothing, std::vector<std::vector<RecordScore>>(options.serials.size()));
  for (std::size_t s = 0; s < options.serials.size(); ++s) {
    const std::string& serial = options.serials[s];
    const sim::GyroPhysics physics(sim::ParamsForSerial(serial, options.profile));
    for (int k = 0; k < options.test_records_per_scenario; ++k) {
      GYRO_ASSIGN_OR_RETURN(sim::SimulatedRecord sim,
                            sim::Simulate(serial, experiment.scenario,
                                          options.first_test_seed + static_cast<std::uint64_t>(k),
                                          TestOptions(options.profile, experiment, k)));
      oracle[s].push_back(Score(sim.record, sim.truth.drift_hz));
      const std::vector<double> guarded = Guarded(sim.record.intensity_v);
      for (std::size_t j = 0; j < kNumSmoothing; ++j) {
        const std::vector<double> intensity =
            Smoothed(physics, sim.truth, sim.record, guarded, kBoundSmoothingS[j]);
        bound[j][s].push_back(
            Score(sim.record, sim::KnownLawDrift(physics.params(), sim.truth, intensity)));
      }
    }
  }
  Fill(oracle, rows.oracle);
  std::size_t best = 0;
  double best_ratio = 0.0;
  for (std::size_t j = 0; j < kNumSmoothing; ++j) {
    std::vector<RecordScore> all;
    for (const std::vector<RecordScore>& v : bound[j]) all.insert(all.end(), v.begin(), v.end());
    const double ratio = AggregateScores(all).ratio;
    if (j == 0 || ratio < best_ratio) {
      best = j;
      best_ratio = ratio;
    }
  }
  Fill(bound[best], rows.bound);
  rows.bound.smoothing_s = kBoundSmoothingS[best];
  return rows;
}

}  // namespace gyrocomp
