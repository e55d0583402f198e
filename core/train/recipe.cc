#include "core/train/recipe.h"

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"

namespace gyrocomp {
namespace {

// The paper, as published: 3x5x1, traingdx with MATLAB's defaults, one
// initialisation, no early stopping beyond MATLAB's own.
Recipe PaperRecipe() {
  Recipe r;
  r.hidden = {5};
  r.trainer = TrainerKind::kTraingdx;
  r.max_epochs = 1000;
  r.restarts = 1;
  r.ensemble = 1;
  return r;
}

// Prior art: multivariate linear regression of the bias step on the same
// three features.
Recipe LinearRecipe() {
  Recipe r;
  r.hidden = {};
  r.trainer = TrainerKind::kLinear;
  r.restarts = 1;
  return r;
}

// Levenberg-Marquardt from several initialisations, selected by the held-out
// compensated std ratio.
Recipe LmRecipe() {
  Recipe r;
  r.hidden = {5};
  r.trainer = TrainerKind::kTrainlm;
  r.max_epochs = 200;
  r.min_grad = 1e-7;  // MATLAB trainlm's default
  r.restarts = 8;
  r.ensemble = 1;
  return r;
}

// The lm recipe's best members averaged: averaging cancels the independent
// part of each member's per-step bias, which integration would otherwise
// turn into a linear drift.
Recipe EnsembleRecipe() {
  Recipe r = LmRecipe();
  r.restarts = 10;
  r.ensemble = 5;
  return r;
}

// lm, then each restart refined in output-error mode: Levenberg-Marquardt on
// the compensated residual of the training records (drift_refine.h), early
// stopped on the held-out ratio.
Recipe DriftRecipe() {
  Recipe r = LmRecipe();
  r.restarts = 6;
  r.drift_epochs = 60;
  return r;
}

// Output-error ensemble (docs/METHOD.md), the default's families: every member is
// trained for the compensated residual itself, not for the one-step targets.
// 12 members of 3x20x1 with anchored steps; each member's hidden layer is
// spread over the scales of the intensity rate and its output layer solved
// in closed form on the drift objective (output_error_start.h), records
// weighted by their raw variance^-1/4 (drift_refine.h). All members are
// averaged. No validation tail is split off: records are held out whole for
// the reported held-out figures. Mode hops are tracked (hop_fit.h), since a
// memoryless network cannot tell the modes apart. Why these values:
// docs/REPRODUCTION.md (#members, #mode-hops).
Recipe OutputErrorRecipe() {
  Recipe r;
  r.hidden = {20};
  r.trainer = TrainerKind::kTrainlm;  // not run: the start trains the member
  r.start = MemberStart::kOutputError;
  r.anchored = true;
  r.drift_weight_exponent = 0.25;
  r.validation_fraction = 0.0;
  r.restarts = 12;
  r.ensemble = 12;
  r.hop_tracking = true;
  return r;
}

// The default (docs/METHOD.md, "Family selection"): `oe` with and without
// hop tracking, the one that does better on the gyro's own training records
// left out one at a time (family_select.h). Hop tracking is what makes mode
// hops work on a gyro whose hops the tracker reads correctly, and what makes
// them worse than no compensation on one whose it does not (neighbour-mode
// starts, hops of two free spectral ranges, a monitor gain ramp as large as a
// hop: docs/REPRODUCTION.md, "The hard bench").
Recipe AutoRecipe() {
  Recipe r = OutputErrorRecipe();
  r.candidates = {"oe", "oe:hop_tracking=0"};
  return r;
}

// Every recipe by name, in RecipeNames() order; the factories leave the
// name to this table.
struct NamedRecipe {
  const char* name;
  Recipe (*make)();
};
constexpr NamedRecipe kRecipes[] = {
    {"paper", PaperRecipe},       {"linear", LinearRecipe}, {"lm", LmRecipe},
    {"ensemble", EnsembleRecipe}, {"drift", DriftRecipe},   {"oe", OutputErrorRecipe},
    {"auto", AutoRecipe},
};

}  // namespace

std::vector<std::string> RecipeNames() {
  std::vector<std::string> names;
  for (const NamedRecipe& r : kRecipes) names.push_back(r.name);
  return names;
}

// The recipe that measured best on held-out simulated records of both
// benches (docs/REPRODUCTION.md): `oe` on the easy one, where it chooses
// hop tracking, and better than `oe` on the hard one, where it does not.
std::string DefaultRecipeName() { return "auto"; }

absl::StatusOr<Recipe> RecipeByName(absl::string_view name) {
  for (const NamedRecipe& named : kRecipes) {
    if (name != named.name) continue;
    Recipe r = named.make();
    r.name = named.name;
    return r;
  }
  return absl::NotFoundError(absl::StrCat("unknown recipe '", name,
                                          "' (known: ", absl::StrJoin(RecipeNames(), ", "), ")"));
}

}  // namespace gyrocomp
