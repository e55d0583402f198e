#ifndef GYROCOMP_CORE_TRAIN_TRAINGDX_H_
#define GYROCOMP_CORE_TRAIN_TRAINGDX_H_

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/nn/network.h"
#include "core/train/dataset.h"
#include "core/train/train_hooks.h"
#include "core/train/train_result.h"

namespace gyrocomp {

// Parameters of TrainGdx. Defaults are MATLAB's documented traingdx defaults.
struct GdxOptions {
  int epochs = 1000;           // maximum number of epochs (steps)
  double goal = 0.0;           // stop when training perf <= goal
  double lr = 0.01;            // initial learning rate
  double lr_inc = 1.05;        // lr multiplier after a step that lowered perf
  double lr_dec = 0.7;         // lr multiplier after a rejected step
  double max_perf_inc = 1.04;  // reject a step raising perf by more than this
  double mc = 0.9;             // momentum constant
  double min_grad = 1e-5;      // stop when ||d perf / d p|| <= min_grad
  int max_fail = 6;            // validation failures before stopping
  double weight_decay = 0.0;   // L2 penalty in the objective (objective.h)
};

// Full-batch gradient descent with momentum and an adaptive learning rate,
// step for step as MATLAB's traingdx.m. With gX = -d perf / d p and dX the
// previous change:
//   dX = mc dX + (1 - mc) lr gX;   X2 = X + dX;   perf2 = perf(X2)
//   if perf2 / perf > max_perf_inc (or perf2 is not finite): X2 is discarded,
//       lr *= lr_dec, and the next step drops momentum: dX = lr gX
//       (MATLAB sets dX = lr gX, which the next update turns into
//       mc lr gX + (1 - mc) lr gX; here the next step uses mc = 0, the same
//       step without the extra rounding). The very first step is dX = lr gX
//       for the same reason.
//   else: if perf2 < perf, lr *= lr_inc; X = X2.
// Stopping is checked at the top of every epoch, in MATLAB's order: goal,
// epoch limit, min_grad, validation (see EarlyStopping). The returned
// network is MATLAB's best_net (train_result.h). perf is the objective in
// objective.h; the gradient is exact (backpropagation), not estimated.
//
// `validation` may be null or empty (no early stopping).
// Errors: INVALID_ARGUMENT for an option out of MATLAB's accepted range (lr,
// goal, min_grad, weight_decay >= 0; lr_inc, max_perf_inc >= 1; lr_dec and mc
// in [0, 1]; epochs >= 0; max_fail >= 1; all finite), a network with more
// than one output, an empty training set, non-matching shapes or a
// non-finite initial perf; CANCELLED when hooks.cancelled() returned true.
// Deterministic: the same network, data and options give bit-identical
// results. Thread safety: reentrant; the hooks run on the calling thread.
absl::StatusOr<TrainerResult> TrainGdx(const Network& initial, const Dataset& train,
                                       const Dataset* validation, const GdxOptions& options,
                                       const TrainHooks& hooks = {});

// The option checks TrainGdx performs (OK or INVALID_ARGUMENT).
absl::Status ValidateGdxOptions(const GdxOptions& options);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_TRAINGDX_H_
