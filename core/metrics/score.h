#ifndef GYROCOMP_CORE_METRICS_SCORE_H_
#define GYROCOMP_CORE_METRICS_SCORE_H_

#include <cstdint>
#include <optional>
#include <vector>

#include "absl/status/status.h"
#include "core/metrics/allan.h"
#include "core/metrics/noise_coefficients.h"

namespace gyrocomp {

// How well a compensation did, on one record (RecordScore) or on several
// pooled (OverallScore): raw bias_hz b_t against the compensated bias
// c_t = b_t - D_t (D the predicted drift, D_0 = D_1 = 0, see
// core/model/compensator.h). Every field is in Hz unless named otherwise.
// Plain value types.
struct ScoreFigures {
  std::int64_t num_samples = 0;

  // Sample standard deviations (n-1), the method's headline numbers.
  double std_before_hz = 0.0;
  double std_after_hz = 0.0;
  // std_after_hz / std_before_hz (smaller is better). When std_before_hz is
  // 0 it is 1 if std_after_hz is 0 too, else +infinity; never NaN.
  double ratio = 0.0;

  // Per-step error: since Δc_t = Δb_t - ΔD_t and ΔD_t is the network's
  // de-normalised predicted step (b_max - b_min) ŷ_t, Δc_t is the per-step
  // prediction error in Hz. step_rmse_hz = sqrt(mean over t = 2..n-1 of
  // (c_t - c_{t-1})^2), over num_steps = n - 2 steps (t = 1 is skipped:
  // no prediction is made there). The same quantity as the trainer's
  // per-step RMSE in Hz when c comes from the model under test.
  std::int64_t num_steps = 0;
  double step_rmse_hz = 0.0;

  // Bias stability (BiasStability) at kShortStabilityAveragingS (10 s) and
  // kLongStabilityAveragingS (100 s); absent when the record holds fewer than
  // two blocks of that length or the sample period is longer than the
  // averaging.
  std::optional<double> stability_10s_before_hz;
  std::optional<double> stability_10s_after_hz;
  std::optional<double> stability_100s_before_hz;
  std::optional<double> stability_100s_after_hz;

  // Overlapping Allan deviation on the octave grid (OverlappingAllanCurve),
  // same taus before and after, increasing tau.
  std::vector<AllanPoint> adev_before;
  std::vector<AllanPoint> adev_after;

  // IEEE Std 952 noise coefficients fitted to adev_before / adev_after
  // (FitNoiseCoefficients).
  NoiseCoefficients noise_before;
  NoiseCoefficients noise_after;
};

// One record's score: the figures above of that record.
struct RecordScore : ScoreFigures {
  double sample_period_s = 0.0;  // as used for stability and tau
  // The number of blocks each stability figure used (0 when it is absent).
  std::int64_t stability_10s_blocks = 0;
  std::int64_t stability_100s_blocks = 0;
};

// Scores one record. sample_period_s <= 0 means "estimate it from t_s" as the
// mean spacing (t_{n-1} - t_0) / (n - 1); otherwise t_s is not used.
// REQUIRES: ValidateScoreInputs(...) is OK (callers at a trust boundary
// should call it first). Thread-safe.
RecordScore ScoreCompensation(const std::vector<double>& t_s, const std::vector<double>& bias_hz,
                              const std::vector<double>& compensated_bias_hz,
                              double sample_period_s);

// OK, or INVALID_ARGUMENT when: the three vectors differ in length, there
// are fewer than 3 samples (no step to score), a value is not finite, t_s is
// not strictly increasing, or sample_period_s is NaN/Inf. The message names
// the sample index and field.
absl::Status ValidateScoreInputs(const std::vector<double>& t_s, const std::vector<double>& bias_hz,
                                 const std::vector<double>& compensated_bias_hz,
                                 double sample_period_s);

// Several records scored together. Concatenating records would be wrong for
// the std: their mean offsets differ and the compensation does not remove
// offsets, so the between-record spread would swamp the result. Instead each
// figure pools per-record quantities:
//  - std_*_hz: pooled standard deviation,
//      sqrt( Σ_r (n_r - 1) s_r^2 / Σ_r (n_r - 1) ),
//    the within-record spread weighted by degrees of freedom;
//  - ratio: overall std_after_hz / overall std_before_hz (rule as above);
//  - step_rmse_hz: RMS over all steps of all records,
//      sqrt( Σ_r num_steps_r rmse_r^2 / Σ_r num_steps_r );
//  - stability_*: pooled like the std over the records that have it, with
//    weights (blocks_r - 1); absent when no record has it;
//  - adev_*: at each tau_s present in any record, pooled AVAR
//      Σ_r terms_r adev_r^2 / Σ_r terms_r, then sqrt; num_terms is the sum.
//    Records with different sample periods contribute at different taus;
//  - noise_*: fitted to the pooled adev_* curves.
struct OverallScore : ScoreFigures {
  int num_records = 0;
};

// An empty input gives num_records 0, zero figures, ratio 1 and no
// stability or Allan points.
OverallScore AggregateScores(const std::vector<RecordScore>& records);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_METRICS_SCORE_H_
