#ifndef GYROCOMP_CORE_METRICS_SCORE_JSON_H_
#define GYROCOMP_CORE_METRICS_SCORE_JSON_H_

#include <optional>

#include "core/metrics/score.h"
#include "core/metrics/units.h"
#include "nlohmann/json.hpp"

namespace gyrocomp {

// JSON for scores, with exactly the key names docs/CLI.md lists:
// num_samples, std_before_hz, std_after_hz, ratio, step_rmse_hz,
// stability_10s_before_hz, stability_10s_after_hz, stability_100s_before_hz,
// stability_100s_after_hz (null when the record is too short), adev_before /
// adev_after as [{"tau_s", "adev_hz"}], and the noise coefficients as
// AddNoiseJson (core/metrics/noise_json.h) writes them. With `deg_per_h`,
// std_*_deg_per_h, step_rmse_deg_per_h, adev_deg_per_h and the noise
// figures' deg/h values come beside the Hz keys. OverallJson adds
// num_records. The CLI's --json and the console's Evaluate page both write
// these.
nlohmann::json ScoreJson(const RecordScore& score,
                         const std::optional<ScaleFactor>& deg_per_h = std::nullopt);
nlohmann::json OverallJson(const OverallScore& score,
                           const std::optional<ScaleFactor>& deg_per_h = std::nullopt);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_METRICS_SCORE_JSON_H_
