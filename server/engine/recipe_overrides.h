#ifndef GYROCOMP_SERVER_ENGINE_RECIPE_OVERRIDES_H_
#define GYROCOMP_SERVER_ENGINE_RECIPE_OVERRIDES_H_

#include <map>
#include <string>

#include "absl/status/statusor.h"
#include "core/train/recipe.h"

namespace gyrocomp {

// The recipe a Train call asks for: the named preset (empty name: the
// default recipe) with fields overridden by name through
// ApplyRecipeOption (core/train/recipe_options.h lists the keys), then
// checked with ValidateRecipe. NOT_FOUND for an unknown recipe name;
// INVALID_ARGUMENT naming the key for an unknown key or a value that does
// not parse or is out of bounds. The returned recipe keeps the preset's
// name.
absl::StatusOr<Recipe> BuildRecipe(const std::string& name,
                                   const std::map<std::string, std::string>& overrides);

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_RECIPE_OVERRIDES_H_
