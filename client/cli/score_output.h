#ifndef GYROCOMP_CLIENT_CLI_SCORE_OUTPUT_H_
#define GYROCOMP_CLIENT_CLI_SCORE_OUTPUT_H_

#include <ostream>

#include "client/cli/units_flags.h"
#include "core/live/evaluate.h"
#include "nlohmann/json.hpp"

namespace gyrocomp::cli {

// gyrocomp::ScoreJson / OverallJson (core/metrics/score_json.h) with the
// deg/h keys when `units` asks for them.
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
