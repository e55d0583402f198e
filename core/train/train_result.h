#ifndef GYROCOMP_CORE_TRAIN_TRAIN_RESULT_H_
#define GYROCOMP_CORE_TRAIN_TRAIN_RESULT_H_

#include <string_view>

#include "core/nn/network.h"

namespace gyrocomp {

// Why a trainer stopped. A cancelled run is not a result: it is reported as
// a CANCELLED status (train_hooks.h).
enum class StopReason {
  kMaxEpochs,   // the epoch limit was reached
  kGoal,        // training perf <= goal
  kMinGrad,     // gradient norm <= min_grad
  kValidation,  // validation perf failed to improve max_fail times
  kMaxMu,       // trainlm: mu reached mu_max
  kClosedForm,  // solved directly (linear least squares), no iterations
};

// "max_epochs", "goal", "min_grad", "validation", "max_mu", "closed_form".
std::string_view StopReasonName(StopReason reason);

// Outcome of a successful training run.
struct TrainerResult {
  // The network returned, MATLAB's best_net: with a validation set, the
  // parameters of the lowest validation perf seen; without one, those of the
  // lowest training perf.
  Network network;
  StopReason stop_reason = StopReason::kMaxEpochs;
  int epochs = 0;                // steps run (rejected steps included)
  int best_epoch = 0;            // epoch whose parameters `network` holds
  double train_perf = 0.0;       // objective of `network` on the training set
  double validation_perf = 0.0;  // mse of `network` on validation; 0 if none
  bool has_validation = false;
  double gradient_norm = 0.0;  // at the last epoch
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_TRAIN_RESULT_H_
