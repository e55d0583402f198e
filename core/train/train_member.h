#ifndef GYROCOMP_CORE_TRAIN_TRAIN_MEMBER_H_
#define GYROCOMP_CORE_TRAIN_TRAIN_MEMBER_H_

#include <cstdint>
#include <functional>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "core/data/features.h"
#include "core/nn/network.h"
#include "core/train/drift_refine.h"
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

// Trains one network on the one-step targets the way `recipe` says
// (trainer, epochs, goal, min_grad, early stopping on `validation` when it
// has samples, weight decay) from the initialisation drawn with `seed`.
// goal_mse is the recipe's goal converted to normalised units. The linear
// trainer ignores the seed. CANCELLED when cancelled() returns true between
// epochs.
absl::StatusOr<TrainedMember> TrainMember(const Recipe& recipe, const FeatureSet& train,
                                          const FeatureSet& validation, double goal_mse,
                                          std::uint64_t seed, const MemberEpochFn& on_epoch,
                                          const std::function<bool()>& cancelled);

// Everything the members of one fit train on, normalised.
struct MemberData {
  FeatureSet train;                      // one-step pairs of the training part
  FeatureSet held_out;                   // of the held-out tails
  std::vector<DriftRecord> drift_train;  // filled when the recipe needs them
  std::vector<DriftRecord> drift_held_out;
  double goal_mse = 0.0;
};

// A member and, when it has them, its held-out drift curves: per training
// record, the drift predicted with that record left out of the fit
// (output_error_start.h). Empty when the member cannot provide them (one
// record, a one-step start, or drift refinement after the start).
struct BuiltMember {
  TrainedMember member;
  std::vector<Eigen::VectorXd> held_out_drift;
  std::vector<Eigen::VectorXd> held_out_theta;  // OutputErrorMember's, beside the curves
  Eigen::VectorXd mode_coefficients;            // OutputErrorMember's, or empty
};

// (phase, epoch, train figure, held-out figure) as FitProgress reports them.
using MemberProgressFn = std::function<void(const char*, int, double, double)>;

// Builds member `index` of a fit: starts it as recipe.start says (one-step
// training, or the output-error start) and refines it on the drift objective
// when recipe.drift_epochs > 0. Errors as TrainMember, StartOutputError and
// RefineOnDrift; CANCELLED when cancelled() returns true.
absl::StatusOr<BuiltMember> BuildMember(const Recipe& recipe, const MemberData& data,
                                        std::uint64_t seed, const MemberProgressFn& progress,
                                        const std::function<bool()>& cancelled);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_TRAIN_MEMBER_H_
