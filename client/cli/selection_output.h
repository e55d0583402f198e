#ifndef GYROCOMP_CLIENT_CLI_SELECTION_OUTPUT_H_
#define GYROCOMP_CLIENT_CLI_SELECTION_OUTPUT_H_

#include <string>
#include <vector>

#include "core/train/fit.h"
#include "nlohmann/json.hpp"

namespace gyrocomp::cli {

// A family selection (the default recipe `auto`, core/train/family_select.h)
// as `fit` and `train` show it. Both do nothing for a recipe that selects
// no family (no candidates).

// Adds "candidates" (recipe, heldout_ratio, selection_score,
// worst_record_ratio, rejected per candidate, in the recipe's order),
// "selected" and "selection_reason" to `j`.
void AddSelectionJson(nlohmann::json& j, const std::vector<CandidateScore>& candidates,
                      const std::string& selected, const std::string& reason);

// A table of the candidates, the stored one marked, then the line
// "selected <spec>: <reason>"; ends in a newline; empty without candidates.
std::string SelectionText(const std::vector<CandidateScore>& candidates,
                          const std::string& selected, const std::string& reason);

}  // namespace gyrocomp::cli

#endif  // GYROCOMP_CLIENT_CLI_SELECTION_OUTPUT_H_
