#include "client/cli/inputs.h"

#include "core/base/status_macros.h"
#include "core/data/csv.h"
#include "core/train/recipe_options.h"

namespace gyrocomp::cli {

absl::StatusOr<std::vector<Record>> ReadRecords(const std::vector<std::string>& paths) {
  std::vector<Record> all;
  for (const std::string& path : paths) {
    GYRO_ASSIGN_OR_RETURN(std::vector<Record> records, ReadCsvFile(path));
    for (Record& r : records) all.push_back(std::move(r));
  }
  return all;
}

absl::StatusOr<Recipe> ResolveRecipe(const std::string& name,
                                     const std::vector<std::string>& overrides) {
  GYRO_ASSIGN_OR_RETURN(Recipe recipe, RecipeFromSpec(name.empty() ? DefaultRecipeName() : name));
  for (const std::string& kv : overrides) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos) {
      return absl::InvalidArgumentError("recipe option '" + kv + "' is not key=value");
    }
    GYRO_RETURN_IF_ERROR(ApplyRecipeOption(recipe, kv.substr(0, eq), kv.substr(eq + 1)));
  }
  return recipe;
}

}  // namespace gyrocomp::cli
