#include "core/train/recipe_options.h"

#include <charconv>
#include <cmath>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "core/nn/network.h"

namespace gyrocomp {
namespace {

// Bounds that keep one training call inside what a server can afford.
constexpr int kMaxHiddenLayers = 4;
constexpr int kMaxEpochs = 100000;
constexpr int kMaxRestarts = 64;

absl::Status Bad(absl::string_view key, absl::string_view value, absl::string_view why) {
  return absl::InvalidArgumentError(absl::StrCat("recipe option ", key, "='", value, "': ", why));
}

absl::Status ParseInt(absl::string_view key, absl::string_view value, int lo, int hi, int& out) {
  int v = 0;
  if (!absl::SimpleAtoi(value, &v)) return Bad(key, value, "not an integer");
  if (v < lo || v > hi) return Bad(key, value, absl::StrCat("must be in [", lo, ", ", hi, "]"));
  out = v;
  return absl::OkStatus();
}

absl::Status ParseDouble(absl::string_view key, absl::string_view value, double lo, double hi,
                         double& out) {
  double v = 0;
  if (!absl::SimpleAtod(value, &v) || !std::isfinite(v)) return Bad(key, value, "not a number");
  if (v < lo || v > hi) return Bad(key, value, absl::StrCat("must be in [", lo, ", ", hi, "]"));
  out = v;
  return absl::OkStatus();
}

absl::Status ParseBool(absl::string_view key, absl::string_view value, bool& out) {
  if (value == "true" || value == "1") {
    out = true;
  } else if (value == "false" || value == "0") {
    out = false;
  } else {
    return Bad(key, value, "expected true or false");
  }
  return absl::OkStatus();
}

absl::Status ParseHidden(absl::string_view value, std::vector<int>& out) {
  std::vector<int> sizes;
  if (!value.empty()) {
    for (absl::string_view part : absl::StrSplit(value, ',')) {
      int v = 0;
      if (absl::Status s = ParseInt("hidden", part, 1, Network::kMaxWidth, v); !s.ok()) return s;
      sizes.push_back(v);
    }
  }
  if (static_cast<int>(sizes.size()) > kMaxHiddenLayers) {
    return Bad("hidden", value, absl::StrCat("at most ", kMaxHiddenLayers, " hidden layers"));
  }
  out = std::move(sizes);
  return absl::OkStatus();
}

}  // namespace

absl::string_view TrainerName(TrainerKind kind) {
  switch (kind) {
    case TrainerKind::kLinear:
      return "linear";
    case TrainerKind::kTraingdx:
      return "traingdx";
    case TrainerKind::kTrainlm:
      return "trainlm";
  }
  return "unknown";
}

absl::Status ApplyRecipeOption(Recipe& r, absl::string_view key, absl::string_view value) {
  if (key == "hidden") return ParseHidden(value, r.hidden);
  if (key == "trainer") {
    for (TrainerKind k : {TrainerKind::kLinear, TrainerKind::kTraingdx, TrainerKind::kTrainlm}) {
      if (value == TrainerName(k)) {
        r.trainer = k;
        return absl::OkStatus();
      }
    }
    return Bad(key, value, "expected linear, traingdx or trainlm");
  }
  if (key == "max_epochs") return ParseInt(key, value, 1, kMaxEpochs, r.max_epochs);
  if (key == "goal_rmse_hz") return ParseDouble(key, value, 0.0, 1e6, r.goal_rmse_hz);
  if (key == "min_grad") return ParseDouble(key, value, 0.0, 1.0, r.min_grad);
  if (key == "max_fail") return ParseInt(key, value, 1, kMaxEpochs, r.max_fail);
  if (key == "restarts") return ParseInt(key, value, 1, kMaxRestarts, r.restarts);
  if (key == "ensemble") return ParseInt(key, value, 1, kMaxRestarts, r.ensemble);
  if (key == "drift_epochs") return ParseInt(key, value, 0, kMaxEpochs, r.drift_epochs);
  if (key == "drift_weight_exponent") {
    return ParseDouble(key, value, 0.0, 2.0, r.drift_weight_exponent);
  }
  if (key == "weight_decay") return ParseDouble(key, value, 0.0, 1.0, r.weight_decay);
  if (key == "validation_fraction") {
    return ParseDouble(key, value, 0.0, 0.5, r.validation_fraction);
  }
  if (key == "seed") {
    std::uint64_t v = 0;
    if (!absl::SimpleAtoi(value, &v)) return Bad(key, value, "not an unsigned integer");
    r.seed = v;
    return absl::OkStatus();
  }
  if (key == "deglitch") return ParseBool(key, value, r.preprocess.deglitch);
  if (key == "anchored") return ParseBool(key, value, r.anchored);
  if (key == "hop_tracking") return ParseBool(key, value, r.hop_tracking);
  if (key == "start") {
    if (value == "one_step") {
      r.start = MemberStart::kOneStep;
    } else if (value == "output_error") {
      r.start = MemberStart::kOutputError;
    } else {
      return Bad(key, value, "expected one_step or output_error");
    }
    return absl::OkStatus();
  }
  if (key == "hampel_half_window") {
    return ParseInt(key, value, 1, 1000, r.preprocess.hampel_half_window);
  }
  if (key == "hampel_threshold") {
    return ParseDouble(key, value, 0.5, 100.0, r.preprocess.hampel_threshold);
  }
  if (key == "oe_level_scale") return ParseDouble(key, value, 0.0, 1e4, r.oe_level_scale);
  if (key == "oe_rate_min") return ParseDouble(key, value, 1e-3, 1e9, r.oe_rate_min);
  if (key == "oe_rate_max") return ParseDouble(key, value, 1e-3, 1e9, r.oe_rate_max);
  if (key == "oe_second_difference_gain") {
    return ParseDouble(key, value, 0.0, 100.0, r.oe_second_difference_gain);
  }
  if (key == "oe_ridge") return ParseDouble(key, value, 0.0, 1.0, r.oe_ridge);
  if (key == "average_factor") return ParseInt(key, value, 1, 10000, r.preprocess.average_factor);
  return absl::InvalidArgumentError(absl::StrCat("unknown recipe option '", key, "'"));
}

absl::Status ValidateRecipe(const Recipe& r) {
  if (r.oe_rate_min > r.oe_rate_max) {
    return absl::InvalidArgumentError(absl::StrCat("recipe: oe_rate_min ", r.oe_rate_min,
                                                   " exceeds oe_rate_max ", r.oe_rate_max));
  }
  if (static_cast<int>(r.hidden.size()) > kMaxHiddenLayers) {
    return absl::InvalidArgumentError("recipe: too many hidden layers");
  }
  for (int h : r.hidden) {
    if (h < 1 || h > Network::kMaxWidth) {
      return absl::InvalidArgumentError(absl::StrCat("recipe: hidden layer size ", h));
    }
  }
  if (r.trainer == TrainerKind::kLinear && !r.hidden.empty()) {
    return absl::InvalidArgumentError("recipe: the linear trainer takes no hidden layers");
  }
  if (r.trainer != TrainerKind::kLinear && r.hidden.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat("recipe: ", TrainerName(r.trainer), " needs at least one hidden layer"));
  }
  if (r.hop_tracking && (r.start != MemberStart::kOutputError || r.drift_epochs > 0)) {
    return absl::InvalidArgumentError(
        "recipe: hop_tracking needs start=output_error and drift_epochs=0");
  }
  if (r.start == MemberStart::kOutputError && r.hidden.empty()) {
    return absl::InvalidArgumentError("recipe: start=output_error needs a hidden layer");
  }
  if (!(r.drift_weight_exponent >= 0.0 && r.drift_weight_exponent <= 2.0)) {
    return absl::InvalidArgumentError("recipe: drift_weight_exponent must be in [0, 2]");
  }
  if (r.drift_epochs < 0 || r.drift_epochs > kMaxEpochs) {
    return absl::InvalidArgumentError("recipe: drift_epochs out of range");
  }
  if (r.max_epochs < 1 || r.max_epochs > kMaxEpochs) {
    return absl::InvalidArgumentError("recipe: max_epochs out of range");
  }
  if (r.restarts < 1 || r.restarts > kMaxRestarts) {
    return absl::InvalidArgumentError("recipe: restarts out of range");
  }
  if (r.ensemble < 1 || r.ensemble > r.restarts) {
    return absl::InvalidArgumentError("recipe: ensemble must be in [1, restarts]");
  }
  if (!(r.validation_fraction >= 0.0 && r.validation_fraction <= 0.5)) {
    return absl::InvalidArgumentError("recipe: validation_fraction must be in [0, 0.5]");
  }
  if (r.preprocess.hampel_half_window < 1 || !(r.preprocess.hampel_threshold > 0) ||
      r.preprocess.average_factor < 1) {
    return absl::InvalidArgumentError("recipe: preprocessing options out of range");
  }
  if (!(r.weight_decay >= 0.0) || !(r.goal_rmse_hz >= 0.0) || !(r.min_grad >= 0.0) ||
      r.max_fail < 1) {
    return absl::InvalidArgumentError("recipe: a stopping or penalty option is negative");
  }
  return absl::OkStatus();
}

absl::StatusOr<Recipe> RecipeWithOptions(
    absl::string_view name,
    const std::vector<std::pair<absl::string_view, absl::string_view>>& options) {
  absl::StatusOr<Recipe> recipe = RecipeByName(name);
  if (!recipe.ok()) return recipe.status();
  for (const auto& [key, value] : options) {
    // A family selection fits its candidates' own recipes: only the seed
    // reaches them (family_select.h), any other option would be ignored.
    if (!recipe->candidates.empty() && key != "seed") {
      return absl::InvalidArgumentError(
          absl::StrCat("recipe option '", key, "': recipe '", name,
                       "' selects between candidate recipes and takes only seed; train a "
                       "candidate recipe to set other options"));
    }
    if (absl::Status s = ApplyRecipeOption(*recipe, key, value); !s.ok()) return s;
  }
  if (absl::Status s = ValidateRecipe(*recipe); !s.ok()) return s;
  return recipe;
}

absl::StatusOr<Recipe> RecipeFromSpec(absl::string_view spec) {
  const std::vector<absl::string_view> parts = absl::StrSplit(spec, ':');
  std::vector<std::pair<absl::string_view, absl::string_view>> options;
  for (std::size_t i = 1; i < parts.size(); ++i) {
    const std::size_t eq = parts[i].find('=');
    if (eq == absl::string_view::npos) {
      return absl::InvalidArgumentError(
          absl::StrCat("recipe spec '", spec, "': part '", parts[i], "' is not key=value"));
    }
    options.emplace_back(parts[i].substr(0, eq), parts[i].substr(eq + 1));
  }
  absl::StatusOr<Recipe> recipe = RecipeWithOptions(parts[0], options);
  if (!recipe.ok()) return recipe.status();
  recipe->name = std::string(spec);
  return recipe;
}

}  // namespace gyrocomp
