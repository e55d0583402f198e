#ifndef GYROCOMP_CORE_TRAIN_TRAIN_MEMBER_H_
#define GYROCOMP_CORE_TRAIN_TRAIN_MEMBER_H_

#include <cstdint>
#include <functional>

#include "absl/status/statusor.h"
#include "core/data/features.h"
#include "core/nn/network.h"
#include "core/train/recipe.h"

namespace gyrocomp {

// One trained network of a fit: a restart or ensemble member.
struct TrainedMember {
  Network network;
  int epochs = 0;
  double train_mse = 0.0;  // normalised units, on the training features
};

// Epoch callback: (epoch, training MSE, validation MSE or 0), normalised.
using MemberEpochFn = std::function<void(int, double, double)>;

// Trains one network the way `recipe` says (trainer, epochs, goal, min_grad,
// early stopping on `validation` when it has samples, weight decay) from the
// initialisation drawn with `seed`. goal_mse is the recipe's goal converted
// to normalised units. The linear trainer ignores the seed. CANCELLED when
// cancelled() returns true between epochs.
absl::StatusOr<TrainedMember> TrainMember(const Recipe& recipe, const FeatureSet& train,
                                          const FeatureSet& validation, double goal_mse,
                                          std::uint64_t seed, const MemberEpochFn& on_epoch,
                                          const std::function<bool()>& cancelled);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_TRAIN_MEMBER_H_
