#include "server/engine/recipe_overrides.h"

#include "core/train/recipe_options.h"

namespace gyrocomp {

absl::StatusOr<Recipe> BuildRecipe(const std::string& name,
                                   const std::map<std::string, std::string>& overrides) {
  absl::StatusOr<Recipe> recipe = RecipeByName(name.empty() ? DefaultRecipeName() : name);
  if (!recipe.ok()) return recipe.status();
  for (const auto& [key, value] : overrides) {
    if (absl::Status s = ApplyRecipeOption(*recipe, key, value); !s.ok()) return s;
  }
  if (absl::Status s = ValidateRecipe(*recipe); !s.ok()) return s;
  return recipe;
}

}  // namespace gyrocomp
