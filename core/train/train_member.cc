#include "core/train/train_member.h"

#include <optional>
#include <utility>
#include <vector>

#include "core/base/status_macros.h"
#include "core/train/dataset.h"
#include "core/train/linear_fit.h"
#include "core/train/output_error_start.h"
#include "core/train/traingdx.h"
#include "core/train/trainlm.h"

namespace gyrocomp {
namespace {

// Layer sizes of the recipe's network: the features, the hidden layers, one
// output.
std::vector<int> LayerSizes(const Recipe& recipe) {
  std::vector<int> sizes = {kNumFeatures};
  sizes.insert(sizes.end(), recipe.hidden.begin(), recipe.hidden.end());
  sizes.push_back(1);
  return sizes;
}

// The recipe's stopping rules in either trainer's options (GdxOptions,
// LmOptions: the fields of the same names); the rest at their defaults.
template <typename TrainerOptions>
TrainerOptions StoppingOptions(const Recipe& recipe, double goal_mse) {
  TrainerOptions o;
  o.epochs = recipe.max_epochs;
  o.goal = goal_mse;
  o.min_grad = recipe.min_grad;
  o.max_fail = recipe.max_fail;
  o.weight_decay = recipe.weight_decay;
  return o;
}

}  // namespace

absl::StatusOr<TrainedMember> TrainMember(const Recipe& recipe, const FeatureSet& train,
                                          const FeatureSet& validation, double goal_mse,
                                          std::uint64_t seed, const MemberEpochFn& on_epoch,
                                          const std::function<bool()>& cancelled) {
  GYRO_ASSIGN_OR_RETURN(const Dataset train_set, Dataset::FromFeatures(train));
  std::optional<Dataset> val_set;
  if (validation.num_samples() > 0) {
    GYRO_ASSIGN_OR_RETURN(val_set, Dataset::FromFeatures(validation));
  }
  const Dataset* val = val_set ? &*val_set : nullptr;

  TrainHooks hooks;
  hooks.cancelled = cancelled;
  if (on_epoch) {
    hooks.on_epoch = [&on_epoch](const EpochReport& e) {
      on_epoch(e.epoch, e.train_perf, e.validation_perf);
    };
  }

  auto train_one = [&]() -> absl::StatusOr<TrainerResult> {
    if (recipe.trainer == TrainerKind::kLinear) {
      return TrainLinear(train_set, val, recipe.weight_decay);
    }
    GYRO_ASSIGN_OR_RETURN(const Network initial, Network::CreateRandom(LayerSizes(recipe), seed));
    if (recipe.trainer == TrainerKind::kTraingdx) {
      return TrainGdx(initial, train_set, val, StoppingOptions<GdxOptions>(recipe, goal_mse),
                      hooks);
    }
    return TrainLm(initial, train_set, val, StoppingOptions<LmOptions>(recipe, goal_mse), hooks);
  };
  GYRO_ASSIGN_OR_RETURN(TrainerResult result, train_one());
  return TrainedMember{std::move(result.network), result.epochs, result.train_perf};
}

namespace {

absl::StatusOr<BuiltMember> StartMember(const Recipe& recipe, const MemberData& data,
                                        std::uint64_t seed, const MemberProgressFn& progress,
                                        const std::function<bool()>& cancelled) {
  if (recipe.start == MemberStart::kOutputError) {
    OutputErrorOptions o;
    o.anchored = recipe.anchored;
    o.level_scale = recipe.oe_level_scale;
    o.rate_min = recipe.oe_rate_min;
    o.rate_max = recipe.oe_rate_max;
    o.second_difference_gain = recipe.oe_second_difference_gain;
    o.ridge = recipe.oe_ridge;
    GYRO_ASSIGN_OR_RETURN(OutputErrorMember start,
                          StartOutputError(LayerSizes(recipe), data.drift_train, o, seed));
    if (progress) progress("train", 0, 0.0, 0.0);
    return BuiltMember{TrainedMember{std::move(start.network), 0, 0.0},
                       std::move(start.held_out_drift), std::move(start.held_out_theta),
                       std::move(start.mode_coefficients)};
  }
  auto on_epoch = [&](int epoch, double mse, double val_mse) {
    if (progress) progress("train", epoch, mse, val_mse);
  };
  GYRO_ASSIGN_OR_RETURN(
      TrainedMember member,
      TrainMember(recipe, data.train, data.held_out, data.goal_mse, seed, on_epoch, cancelled));
  return BuiltMember{std::move(member), {}, {}, {}};
}

}  // namespace

absl::StatusOr<BuiltMember> BuildMember(const Recipe& recipe, const MemberData& data,
                                        std::uint64_t seed, const MemberProgressFn& progress,
                                        const std::function<bool()>& cancelled) {
  if (cancelled && cancelled()) return absl::CancelledError("training cancelled");
  GYRO_ASSIGN_OR_RETURN(BuiltMember built, StartMember(recipe, data, seed, progress, cancelled));
  if (recipe.drift_epochs > 0) {
    DriftRefineOptions o;
    o.epochs = recipe.drift_epochs;
    o.max_fail = recipe.max_fail;
    o.weight_decay = recipe.weight_decay;
    o.anchored = recipe.anchored;
    auto on_drift = [&](int epoch, double train_ratio, double held_ratio) {
      if (progress) progress("refine", epoch, train_ratio, held_ratio);
    };
    GYRO_ASSIGN_OR_RETURN(DriftRefineResult refined,
                          RefineOnDrift(built.member.network, data.drift_train, data.drift_held_out,
                                        o, on_drift, cancelled));
    built.member.network = std::move(refined.network);
    built.member.epochs += refined.epochs;
    built.held_out_drift.clear();  // they described the network before refinement
    built.held_out_theta.clear();
  }
  return built;
}

}  // namespace gyrocomp
