#ifndef GYROCOMP_CORE_METRICS_NOISE_JSON_H_
#define GYROCOMP_CORE_METRICS_NOISE_JSON_H_

#include <functional>
#include <optional>
#include <vector>

#include "core/metrics/noise_coefficients.h"
#include "core/metrics/units.h"
#include "nlohmann/json.hpp"

namespace gyrocomp {

// One coefficient: its JSON key, its label, its Hz and deg/h units and JSON
// value keys, and how a value in the Hz unit becomes deg/h.
struct NoiseTermSpec {
  const char* key;
  const char* label;
  const char* hz_unit;
  const char* hz_key;
  const char* deg_unit;
  const char* deg_key;
  std::function<double(const ScaleFactor&, double)> to_deg;
  NoiseTerm NoiseCoefficients::*member;
};
// N, B, K, R in that order.
const std::vector<NoiseTermSpec>& NoiseTermSpecs();

// The datasheet figures of one score: bias stability at 10 s / 100 s and the
// IEEE Std 952 noise coefficients, before and after compensation, in Hz.
struct NoiseSummary {
  double std_before_hz = 0.0;
  double std_after_hz = 0.0;
  double step_rmse_hz = 0.0;
  std::optional<double> stability_10s_before_hz;
  std::optional<double> stability_10s_after_hz;
  std::optional<double> stability_100s_before_hz;
  std::optional<double> stability_100s_after_hz;
  NoiseCoefficients before;
  NoiseCoefficients after;
};

// From any score with those field names (core RecordScore / OverallScore,
// the client's EvaluatedRecord).
template <typename Score>
NoiseSummary SummarizeNoise(const Score& s) {
  return {s.std_before_hz,           s.std_after_hz,           s.step_rmse_hz,
          s.stability_10s_before_hz, s.stability_10s_after_hz, s.stability_100s_before_hz,
          s.stability_100s_after_hz, s.noise_before,           s.noise_after};
}

// {"noise_before": {...}, "noise_after": {...}} with, per term,
// "identified", the value in its Hz unit (e.g. "angle_random_walk":
// {"value_hz_sqrt_s", ...}), "relative_uncertainty", "tau_min_s",
// "tau_max_s", "num_points"; with `deg_per_h` each term also has its deg/h
// value (e.g. "value_deg_per_sqrt_h") and the object gets
// scale_factor_hz_per_deg_per_h, std_before_deg_per_h, std_after_deg_per_h,
// step_rmse_deg_per_h, stability_10s_before_deg_per_h and the like beside
// the Hz keys, which are always there.
void AddNoiseJson(const NoiseSummary& s, const std::optional<ScaleFactor>& deg_per_h,
                  nlohmann::json* out);

// The coefficients back from one "noise_before" / "noise_after" object of
// AddNoiseJson (the Hz values, which are always there). A term missing or
// not an object, and a non-object `j` (old output without them), read as not
// identified. Throws nlohmann::json::exception for a wrongly typed field.
NoiseCoefficients NoiseCoefficientsFromJson(const nlohmann::json& j);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_METRICS_NOISE_JSON_H_
