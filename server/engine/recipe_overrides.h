#ifndef GYROCOMP_SERVER_ENGINE_RECIPE_OVERRIDES_H_
#define GYROCOMP_SERVER_ENGINE_RECIPE_OVERRIDES_H_

#include <map>
#include <string>

#include "absl/status/statusor.h"
#include "core/train/recipe.h"

namespace gyrocomp {

// The recipe a Train call asks for: the named preset (empty name: the
// default recipe) with fields overridden by name. Keys and value syntax:
//   hidden               comma-separated layer sizes ("5", "2,3"; "" = linear)
//   trainer              linear | traingdx | trainlm
//   max_epochs, max_fail, restarts, ensemble, hampel_half_window,
//   average_factor       integers
//   goal_rmse_hz, min_grad, weight_decay, validation_fraction,
//   hampel_threshold     numbers
//   seed                 unsigned integer
//   deglitch             true | false
// NOT_FOUND for an unknown recipe name; INVALID_ARGUMENT naming the key for
// an unknown key or a value that does not parse or is out of range. The
// returned recipe keeps the preset's name.
absl::StatusOr<Recipe> BuildRecipe(const std::string& name,
                                   const std::map<std::string, std::string>& overrides);

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_RECIPE_OVERRIDES_H_
