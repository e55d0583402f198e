#ifndef GYROCOMP_CLIENT_CLI_SCORE_OUTPUT_H_
#define GYROCOMP_CLIENT_CLI_SCORE_OUTPUT_H_

#include <ostream>

#include "core/live/evaluate.h"
#include "nlohmann/json.hpp"

namespace gyrocomp::cli {

// JSON for scores, with exactly the key names docs/CLI.md lists:
// std_before_hz, std_after_hz, ratio, step_rmse_hz,
// stability_10s_before_hz, stability_10s_after_hz, stability_100s_before_hz,
// stability_100s_after_hz (null when the record is too short), and
// adev_before / adev_after as [{"tau_s", "adev_hz"}].
nlohmann::json ScoreJson(const RecordScore& score);
nlohmann::json OverallJson(const OverallScore& score);
// {"records": [{"name", ...ScoreJson}], "overall": {...}}
nlohmann::json EvaluationJson(const Evaluation& evaluation);

// Tables for people: one row per record plus "overall", then the Allan
// deviation before/after of the overall score.
void PrintEvaluation(std::ostream& out, const Evaluation& evaluation);

}  // namespace gyrocomp::cli

#endif  // GYROCOMP_CLIENT_CLI_SCORE_OUTPUT_H_
