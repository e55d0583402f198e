#include "server/engine/recipe_overrides.h"

#include <cmath>
#include <limits>

#include "absl/strings/ascii.h"
#include "absl/strings/escaping.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"

namespace gyrocomp {
namespace {

absl::Status Bad(const std::string& key, const std::string& value, absl::string_view why) {
  return absl::InvalidArgumentError(absl::StrCat("recipe option ", key, "=\"",
                                                 absl::CHexEscape(value), "\": ", why));
}

absl::Status ParseInt(const std::string& key, const std::string& value, int min, int max,
                      int* out) {
  int v = 0;
  if (!absl::SimpleAtoi(value, &v)) return Bad(key, value, "not an integer");
  if (v < min || v > max) {
    return Bad(key, value, absl::StrCat("must be in [", min, ", ", max, "]"));
  }
  *out = v;
  return absl::OkStatus();
}

absl::Status ParseDouble(const std::string& key, const std::string& value, double min,
                         double max, double* out) {
  double v = 0;
  if (!absl::SimpleAtod(value, &v) || !std::isfinite(v)) return Bad(key, value, "not a number");
  if (v < min || v > max) {
    return Bad(key, value, absl::StrCat("must be in [", min, ", ", max, "]"));
  }
  *out = v;
  return absl::OkStatus();
}

absl::Status ApplyOne(const std::string& key, const std::string& value, Recipe& r) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (key == "hidden") {
    r.hidden.clear();
    if (absl::StripAsciiWhitespace(value).empty()) return absl::OkStatus();
    for (absl::string_view part : absl::StrSplit(value, ',')) {
      int size = 0;
      if (!absl::SimpleAtoi(part, &size) || size < 1 || size > 64) {
        return Bad(key, value, "layer sizes must be integers in [1, 64]");
      }
      r.hidden.push_back(size);
    }
    if (r.hidden.size() > 4) return Bad(key, value, "at most 4 hidden layers");
    return absl::OkStatus();
  }
  if (key == "trainer") {
    if (value == "linear") r.trainer = TrainerKind::kLinear;
    else if (value == "traingdx") r.trainer = TrainerKind::kTraingdx;
    else if (value == "trainlm") r.trainer = TrainerKind::kTrainlm;
    else return Bad(key, value, "expected linear, traingdx or trainlm");
    return absl::OkStatus();
  }
  if (key == "max_epochs") return ParseInt(key, value, 1, 1000000, &r.max_epochs);
  if (key == "max_fail") return ParseInt(key, value, 0, 1000000, &r.max_fail);
  if (key == "restarts") return ParseInt(key, value, 1, 1000, &r.restarts);
  if (key == "ensemble") return ParseInt(key, value, 1, 1000, &r.ensemble);
  if (key == "hampel_half_window") {
    return ParseInt(key, value, 1, 100000, &r.preprocess.hampel_half_window);
  }
  if (key == "average_factor") return ParseInt(key, value, 1, 100000, &r.preprocess.average_factor);
  if (key == "goal_rmse_hz") return ParseDouble(key, value, 0, kInf, &r.goal_rmse_hz);
  if (key == "min_grad") return ParseDouble(key, value, 0, kInf, &r.min_grad);
  if (key == "weight_decay") return ParseDouble(key, value, 0, kInf, &r.weight_decay);
  if (key == "validation_fraction") {
    return ParseDouble(key, value, 0, 0.9, &r.validation_fraction);
  }
  if (key == "hampel_threshold") {
    double v = 0;
    if (absl::Status s = ParseDouble(key, value, 0, kInf, &v); !s.ok()) return s;
    if (v <= 0) return Bad(key, value, "must be positive");
    r.preprocess.hampel_threshold = v;
    return absl::OkStatus();
  }
  if (key == "seed") {
    std::uint64_t v = 0;
    if (!absl::SimpleAtoi(value, &v)) return Bad(key, value, "not an unsigned integer");
    r.seed = v;
    return absl::OkStatus();
  }
  if (key == "deglitch") {
    if (value == "true") r.preprocess.deglitch = true;
    else if (value == "false") r.preprocess.deglitch = false;
    else return Bad(key, value, "expected true or false");
    return absl::OkStatus();
  }
  return absl::InvalidArgumentError(
      absl::StrCat("unknown recipe option \"", absl::CHexEscape(key), "\""));
}

}  // namespace

absl::StatusOr<Recipe> BuildRecipe(const std::string& name,
                                   const std::map<std::string, std::string>& overrides) {
  absl::StatusOr<Recipe> recipe = RecipeByName(name.empty() ? DefaultRecipeName() : name);
  if (!recipe.ok()) return recipe.status();
  for (const auto& [key, value] : overrides) {
    if (absl::Status s = ApplyOne(key, value, *recipe); !s.ok()) return s;
  }
  return recipe;
}

}  // namespace gyrocomp
