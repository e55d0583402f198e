#ifndef GYROCOMP_CORE_TRAIN_RECIPE_H_
#define GYROCOMP_CORE_TRAIN_RECIPE_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "core/data/preprocess.h"

namespace gyrocomp {

enum class TrainerKind {
  kLinear,    // closed-form least squares on the features (prior art)
  kTraingdx,  // gradient descent, momentum, adaptive rate (MATLAB traingdx)
  kTrainlm,   // Levenberg-Marquardt (MATLAB trainlm)
};

// How each network of a fit starts, before any drift refinement.
enum class MemberStart {
  // MATLAB's U(-1, 1) initialisation trained by `trainer` on the one-step
  // targets Δb̄ (the paper's way).
  kOneStep,
  // output_error_init.h: a hidden layer spread over the scales of the
  // intensity rate, output layer solved on the drift objective itself;
  // `trainer` is not run. Needs a hidden layer.
  kOutputError,
};

// A named, fully specified way of training a model. Every field has a
// documented default; RecipeByName() returns the named presets.
struct Recipe {
  std::string name = "custom";
  PreprocessOptions preprocess;
  std::vector<int> hidden = {5};  // hidden layer sizes; empty = linear
  TrainerKind trainer = TrainerKind::kTraingdx;
  int max_epochs = 1000;
  double goal_rmse_hz = 0.0;  // stop when training RMSE reaches it
  double min_grad = 1e-5;
  int max_fail = 6;                  // early-stopping patience (validation)
  int restarts = 1;                  // independent initialisations tried
  int ensemble = 1;                  // best members averaged
  double weight_decay = 0.0;         // L2 penalty on weights (normalised units)
  double validation_fraction = 0.2;  // tail of each record held out
  // Output-error refinement after the one-step trainer (drift_refine.h):
  // Levenberg-Marquardt on the compensated residual itself. 0 = none.
  int drift_epochs = 0;
  // Record weight exponent α of the drift objective (drift_refine.h):
  // 1 weighs every record's squared compensated ratio equally, 0 every
  // record's mean squared residual.
  double drift_weight_exponent = 1.0;
  // Anchored steps f(x) - f(Ī, 0, 0): no drift while intensity holds still
  // (core/model/model.h).
  bool anchored = false;
  MemberStart start = MemberStart::kOneStep;
  // kOutputError only: how the fixed hidden layer is drawn
  // (output_error_start.h explains each).
  double oe_level_scale = 4.0;
  double oe_rate_min = 3.0;
  double oe_rate_max = 30000.0;
  double oe_second_difference_gain = 0.0;
  double oe_ridge = 1e-7;
  // Track longitudinal-mode hops (core/data/hop_filter.h, hop_fit.h):
  // features of the de-hopped intensity and a level per mode, solved with
  // the output layer. kOutputError only, without drift refinement.
  bool hop_tracking = false;
  std::uint64_t seed = 1;
  // Family selection (family_select.h): when not empty, Fit() fits each of
  // these recipe specs (RecipeFromSpec) with this recipe's seed, scores each
  // by leave-one-record-out on the live path and stores the best; the
  // fields above are then unused.
  std::vector<std::string> candidates;
};

// Presets: "paper" (3x5x1 traingdx, faithful), "linear" (prior art), and
// the improved recipes. The default is DefaultRecipeName().
absl::StatusOr<Recipe> RecipeByName(absl::string_view name);
std::vector<std::string> RecipeNames();
std::string DefaultRecipeName();

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_RECIPE_H_
