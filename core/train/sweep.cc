#include "core/train/sweep.h"

#include "absl/strings/str_cat.h"
#include "core/base/status_macros.h"
#include "core/live/evaluate.h"
#include "core/train/recipe_options.h"

namespace gyrocomp {

std::vector<std::vector<int>> PaperSweepArchitectures() {
  return {{2}, {3}, {4}, {5}, {2, 3}, {1, 4}, {6}, {7}, {8}};
}

absl::StatusOr<SweepResult> Sweep(const std::string& serial, const std::vector<Record>& train,
                                  const std::vector<Record>& test, const Recipe& base,
                                  const std::vector<std::vector<int>>& architectures,
                                  const FitHooks& hooks) {
  if (test.empty()) return absl::InvalidArgumentError("sweep needs at least one test record");
  if (architectures.empty()) return absl::InvalidArgumentError("sweep needs an architecture");
  if (base.trainer == TrainerKind::kLinear) {
    return absl::InvalidArgumentError("sweep varies hidden layers; the linear recipe has none");
  }
  if (!base.candidates.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat("sweep varies hidden layers of one recipe; '", base.name,
                     "' selects between candidate recipes (sweep one of them, e.g. oe)"));
  }
  SweepResult result;
  for (const std::vector<int>& hidden : architectures) {
    Recipe recipe = base;
    recipe.hidden = hidden;
    GYRO_ASSIGN_OR_RETURN(FitResult fit, Fit(serial, train, recipe, hooks));
    GYRO_ASSIGN_OR_RETURN(Evaluation eval, EvaluateModel(fit.model, test));
    SweepRow row;
    row.hidden = hidden;
    row.train_rmse_hz = fit.report.train_rmse_hz;
    row.test_rmse_hz = eval.overall.step_rmse_hz;
    row.heldout_ratio = eval.overall.ratio;
    result.rows.push_back(row);
    if (row.heldout_ratio < result.rows[result.picked].heldout_ratio) {
      result.picked = static_cast<int>(result.rows.size()) - 1;
    }
  }
  return result;
}

}  // namespace gyrocomp
