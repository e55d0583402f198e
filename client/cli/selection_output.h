#ifndef GYROCOMP_CLIENT_CLI_SELECTION_OUTPUT_H_
#define GYROCOMP_CLIENT_CLI_SELECTION_OUTPUT_H_

#include <string>
#include <vector>

#include "core/train/fit.h"

namespace gyrocomp::cli {

// A family selection (the default recipe `auto`, core/train/family_select.h)
// as `fit` and `train` print it; its JSON is AddSelectionJson
// (core/train/report_json.h).

// A table of the candidates, the stored one marked, then the line
// "selected <spec>: <reason>"; ends in a newline; empty without candidates.
std::string SelectionText(const std::vector<CandidateScore>& candidates,
                          const std::string& selected, const std::string& reason);

}  // namespace gyrocomp::cli

#endif  // GYROCOMP_CLIENT_CLI_SELECTION_OUTPUT_H_
