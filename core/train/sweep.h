#ifndef GYROCOMP_CORE_TRAIN_SWEEP_H_
#define GYROCOMP_CORE_TRAIN_SWEEP_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/data/record.h"
#include "core/train/fit.h"
#include "core/train/recipe.h"

namespace gyrocomp {

// The hidden-layer configurations of the paper's Table 1:
// 2, 3, 4, 5, {2,3}, {1,4}, 6, 7, 8.
std::vector<std::vector<int>> PaperSweepArchitectures();

struct SweepResult {
  std::vector<SweepRow> rows;  // in the order of the architectures
  int picked = 0;              // index of the row with the lowest held-out ratio
};

// Fits `base` with each hidden configuration on `train` and scores it on
// `test` (EvaluateModel): training RMSE from the fit report, testing RMSE and
// the compensated std ratio from the test records. The picked row is the one
// with the lowest held-out ratio (per-step RMSE is reported, not used: see
// docs/METHOD.md). Errors as Fit() and EvaluateModel(); INVALID_ARGUMENT for
// an empty test set or architecture list.
absl::StatusOr<SweepResult> Sweep(const std::string& serial, const std::vector<Record>& train,
                                  const std::vector<Record>& test, const Recipe& base,
                                  const std::vector<std::vector<int>>& architectures,
                                  const FitHooks& hooks = {});

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_SWEEP_H_
