#ifndef GYROCOMP_CORE_TRAIN_RECIPE_OPTIONS_H_
#define GYROCOMP_CORE_TRAIN_RECIPE_OPTIONS_H_

#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "core/train/recipe.h"

namespace gyrocomp {

// Overrides one recipe field from text, as a bench operator or a TrainSpec
// gives it. Keys: hidden ("5", "2,3", "" for none), trainer
// (linear|traingdx|trainlm), max_epochs, goal_rmse_hz, min_grad, max_fail,
// restarts, ensemble, drift_epochs, drift_weight_exponent, weight_decay,
// validation_fraction, seed, start (one_step|output_error), anchored,
// hop_tracking and
// deglitch (true|false), hampel_half_window, hampel_threshold, average_factor,
// and for the output-error start oe_level_scale, oe_rate_min, oe_rate_max,
// oe_second_difference_gain, oe_ridge.
// INVALID_ARGUMENT naming the key for an unknown key, unparsable value or a
// value outside its bounds (documented in the implementation's table).
absl::Status ApplyRecipeOption(Recipe& recipe, absl::string_view key, absl::string_view value);

// OK when every field is inside its bounds; INVALID_ARGUMENT naming the
// field otherwise. Fit() calls this first.
absl::Status ValidateRecipe(const Recipe& recipe);

absl::string_view TrainerName(TrainerKind kind);

// The preset `name` with `options` applied in order (ApplyRecipeOption),
// then checked (ValidateRecipe); the recipe keeps the preset's name. This is
// how a TrainSpec's recipe name and options become a recipe. NOT_FOUND for
// an unknown preset; INVALID_ARGUMENT as ApplyRecipeOption and
// ValidateRecipe return it.
absl::StatusOr<Recipe> RecipeWithOptions(
    absl::string_view name,
    const std::vector<std::pair<absl::string_view, absl::string_view>>& options);

// A preset with overrides in one string, for experiments and sweeps:
// "NAME" or "NAME:key=value:key=value..." (hidden=2,3 keeps its comma). The
// recipe's name becomes the whole spec, so reports show what was run.
// NOT_FOUND for an unknown preset, INVALID_ARGUMENT naming the part for a
// part that is not key=value or an option ApplyRecipeOption rejects, or a
// result ValidateRecipe rejects.
absl::StatusOr<Recipe> RecipeFromSpec(absl::string_view spec);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_RECIPE_OPTIONS_H_
