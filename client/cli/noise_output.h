#ifndef GYROCOMP_CLIENT_CLI_NOISE_OUTPUT_H_
#define GYROCOMP_CLIENT_CLI_NOISE_OUTPUT_H_

#include <optional>
#include <ostream>
#include <string>

#include "client/cli/units_flags.h"
#include "core/metrics/noise_coefficients.h"
#include "nlohmann/json.hpp"

namespace gyrocomp::cli {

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

// The before/after table an engineer pastes into a test report: one row per
// figure and unit system chosen (Hz and/or deg/h), each coefficient with its
// ±1σ relative uncertainty and the tau range it was read on, or "not
// identifiable".
void PrintNoiseTable(std::ostream& out, const std::string& title, const NoiseSummary& s,
                     const UnitsChoice& units);

// {"noise_before": {...}, "noise_after": {...}} with, per term,
// "identified", the value in its Hz unit (e.g. "angle_random_walk":
// {"value_hz_sqrt_s", ...}), "relative_uncertainty", "tau_min_s",
// "tau_max_s"; with deg/h chosen each term also has its deg/h value (e.g.
// "value_deg_per_sqrt_h") and the object gets std_before_deg_per_h,
// std_after_deg_per_h, step_rmse_deg_per_h, stability_10s_before_deg_per_h
// and the like beside the Hz keys, which are always there.
void AddNoiseJson(const NoiseSummary& s, const UnitsChoice& units, nlohmann::json* out);

// The coefficients back from one "noise_before" / "noise_after" object of
// AddNoiseJson (the Hz values, which are always there). A term missing or
// not an object, and a non-object `j` (old output without them), read as not
// identified. Throws nlohmann::json::exception for a wrongly typed field.
NoiseCoefficients NoiseCoefficientsFromJson(const nlohmann::json& j);

}  // namespace gyrocomp::cli

#endif  // GYROCOMP_CLIENT_CLI_NOISE_OUTPUT_H_
