#ifndef GYROCOMP_CORE_TRAIN_REPORT_JSON_H_
#define GYROCOMP_CORE_TRAIN_REPORT_JSON_H_

#include <string>
#include <vector>

#include "core/train/fit.h"
#include "nlohmann/json.hpp"

namespace gyrocomp {

// The training report as stored in the registry: a JSON object with the
// FitReport's fields under the same names (units in the names, Hz), plus
// "sweep" (rows with hidden, train_rmse_hz, test_rmse_hz, heldout_ratio)
// and "sweep_picked" when a sweep ran, and "heldout_basis" with
// "heldout_records" (rows with name, index, num_samples, std_before_hz,
// std_after_hz, ratio: FitReport::heldout_records) when the report has them,
// "validation_traces" (FitReport::validation_traces, the form of
// validation_trace_json.h) when it has any,
// and for a family selection "candidates" (rows with recipe, heldout_ratio,
// selection_score, worst_record_ratio, rejected, seconds), "selected" and
// "selection_reason".
// Reports stored before these keys existed have none of them; readers treat
// them as optional.
// Adds a family selection's "candidates" (rows with recipe, heldout_ratio,
// selection_score, worst_record_ratio, rejected, seconds, in the recipe's
// order), "selected" and "selection_reason" to `j`; nothing without
// candidates. The one JSON form of a selection (report, `fit`, `train`).
void AddSelectionJson(nlohmann::json& j, const std::vector<CandidateScore>& candidates,
                      const std::string& selected, const std::string& reason);

std::string FitReportToJson(const FitReport& report, const std::vector<SweepRow>& sweep = {},
                            int sweep_picked = 0);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_REPORT_JSON_H_
