#ifndef GYROCOMP_CLIENT_EVALUATE_TYPES_H_
#define GYROCOMP_CLIENT_EVALUATE_TYPES_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/metrics/noise_coefficients.h"

namespace gyrocomp {

// Allan deviation at one averaging time, before and after compensation
// (gyrocomp.v1.AllanPoint).
struct AllanComparison {
  double tau_s = 0.0;           // averaging time, s
  double adev_before_hz = 0.0;  // overlapping Allan deviation, raw bias, Hz
  double adev_after_hz = 0.0;   // the same, compensated bias, Hz
  std::int64_t num_terms = 0;   // squared differences averaged (n - 2m + 1)
};

// Scores of one record, or of all records together
// (gyrocomp.v1.RecordScore; pooled as core/metrics/score.h describes).
// Stability figures are absent when the record is too short for two blocks
// of that averaging time.
struct EvaluatedRecord {
  std::string name;                               // record name, "record N", or "overall"
  std::int64_t num_samples = 0;                   // after the model's preprocessing
  double sample_period_s = 0.0;                   // used for stability and tau, s
  double std_before_hz = 0.0;                     // sample std of the raw bias, Hz
  double std_after_hz = 0.0;                      // sample std of the compensated bias, Hz
  double ratio = 0.0;                             // std_after / std_before (lower is better)
  std::int64_t num_steps = 0;                     // steps scored (n - 2 per record)
  double step_rmse_hz = 0.0;                      // per-step prediction error, Hz
  std::optional<double> stability_10s_before_hz;  // std of 10 s averages, Hz
  std::optional<double> stability_10s_after_hz;
  std::optional<double> stability_100s_before_hz;  // std of 100 s averages, Hz
  std::optional<double> stability_100s_after_hz;
  std::vector<AllanComparison> allan;  // octave grid, increasing tau
  // IEEE Std 952 noise coefficients of the raw / compensated bias, in Hz
  // and seconds (core/metrics/noise_coefficients.h).
  NoiseCoefficients noise_before;
  NoiseCoefficients noise_after;
  // The gyro's scale factor from the registry, Hz per deg/h; 0 when none.
  double scale_factor_hz_per_deg_per_h = 0.0;
};

// Answer of Client::Evaluate (gyrocomp.v1.EvaluateResponse).
struct EvaluateResult {
  std::string serial;
  std::int64_t version = 0;              // the version evaluated
  std::vector<EvaluatedRecord> records;  // in stream order
  EvaluatedRecord overall;               // all records together
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CLIENT_EVALUATE_TYPES_H_
