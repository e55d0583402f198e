#ifndef GYROCOMP_CLIENT_CLI_INPUTS_H_
#define GYROCOMP_CLIENT_CLI_INPUTS_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/data/record.h"
#include "core/train/recipe.h"

namespace gyrocomp::cli {

// Reads every CSV (each one or more records, named after the file).
absl::StatusOr<std::vector<Record>> ReadRecords(const std::vector<std::string>& paths);

// A named recipe preset with "key=value" overrides applied (the keys of
// TrainSpec.recipe_options in the protocol). INVALID_ARGUMENT names a bad
// key or value; NOT_FOUND an unknown recipe.
absl::StatusOr<Recipe> ResolveRecipe(const std::string& name,
                                     const std::vector<std::string>& overrides);

}  // namespace gyrocomp::cli

#endif  // GYROCOMP_CLIENT_CLI_INPUTS_H_
