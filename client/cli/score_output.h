#ifndef GYROCOMP_CLIENT_CLI_SCORE_OUTPUT_H_
#define GYROCOMP_CLIENT_CLI_SCORE_OUTPUT_H_

#include <ostream>

#include "client/cli/units_flags.h"
#include "core/live/evaluate.h"
#include "nlohmann/json.hpp"

namespace gyrocomp::cli {

// JSON for scores, with exactly the key names docs/CLI.md lists:
// std_before_hz, std_after_hz, ratio, step_rmse_hz,
// stability_10s_before_hz, stability_10s_after_hz, stability_100s_before_hz,
// stability_100s_after_hz (null when the record is too short), and
// adev_before / adev_after as [{"tau_s", "adev_hz"}], and the noise
// coefficients as AddNoiseJson (client/cli/noise_output.h) writes them. With
// deg/h chosen, std_*_deg_per_h, step_rmse_deg_per_h and adev_deg_per_h come
// beside the Hz keys.
nlohmann::json ScoreJson(const RecordScore& score, const UnitsChoice& units = {});
nlohmann::json OverallJson(const OverallScore& score, const UnitsChoice& units = {});
// {"records": [{"name", ...ScoreJson}], "overall": {...}}
nlohmann::json EvaluationJson(const Evaluation& evaluation, const UnitsChoice& units = {});

// Tables for people: one row per record plus "overall" (Hz and/or deg/h
// columns as chosen), the Allan deviation before/after of the overall score,
// then its noise table (PrintNoiseTable).
void PrintEvaluation(std::ostream& out, const Evaluation& evaluation,
                     const UnitsChoice& units = {});

}  // namespace gyrocomp::cli

#endif  // GYROCOMP_CLIENT_CLI_SCORE_OUTPUT_H_
