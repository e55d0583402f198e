#ifndef GYROCOMP_CORE_TRAIN_TRAINLM_H_
#define GYROCOMP_CORE_TRAIN_TRAINLM_H_

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/nn/network.h"
#include "core/train/dataset.h"
#include "core/train/train_hooks.h"
#include "core/train/train_result.h"

namespace gyrocomp {

// Parameters of TrainLm. Defaults are MATLAB's documented trainlm defaults.
struct LmOptions {
  int epochs = 1000;          // maximum number of epochs
  double goal = 0.0;          // stop when training perf <= goal
  double min_grad = 1e-7;     // stop when ||d perf / d p|| <= min_grad
  int max_fail = 6;           // validation failures before stopping
  double mu = 0.001;          // initial damping
  double mu_dec = 0.1;        // mu multiplier after a successful step
  double mu_inc = 10.0;       // mu multiplier after a failed trial
  double mu_max = 1e10;       // stop when mu reaches this
  double weight_decay = 0.0;  // L2 penalty in the objective (objective.h)
};

// Levenberg-Marquardt as MATLAB's trainlm.m. Each epoch, with J the N x P
// Jacobian of the residuals e = yhat - y at X (built block by block as J'J
// and J'e, never as a whole; core/nn/derivatives.h):
//   while mu <= mu_max:
//     solve (J'J + c I + mu I) dX = -(J'e + c X)        (Cholesky, LLT)
//     if perf(X + dX) < perf(X): X += dX; mu = max(mu * mu_dec, 1e-20); break
//     mu *= mu_inc
// c = N weight_decay / P makes this the Gauss-Newton step for N * perf
// (objective.h); with weight_decay = 0 it is MATLAB's (J'J + mu I) dX = -J'e
// with mu on MATLAB's scale (sum of squares). A trial whose system is not
// positive definite or whose step is not finite counts as failed. A trial's
// evaluation stops as soon as its perf is known to be no lower, and the
// forward pass of an accepted trial is reused for the next J'J (both
// without changing any result).
// Stopping is checked at the top of every epoch, in MATLAB's order: goal,
// epoch limit, min_grad, mu >= mu_max, validation (EarlyStopping). The
// gradient norm compared with min_grad is ||d perf / d p|| = (2/N)||J'e + cX||
// (the same measure as TrainGdx; MATLAB's trainlm reports the sum-of-squares
// gradient, N/2 times larger). The returned network is MATLAB's best_net.
//
// `validation` may be null or empty (no early stopping).
// Errors: INVALID_ARGUMENT for options out of range (epochs >= 0,
// max_fail >= 1, goal, min_grad, weight_decay >= 0, mu > 0, 0 < mu_dec <= 1,
// mu_inc > 1, mu_max > 0, all finite), a network with more than one
// output, an empty training set, non-matching shapes or a non-finite initial
// perf; CANCELLED when hooks.cancelled() returned true.
// Deterministic: the same network, data and options give bit-identical
// results. Thread safety: reentrant; the hooks run on the calling thread.
absl::StatusOr<TrainerResult> TrainLm(const Network& initial, const Dataset& train,
                                      const Dataset* validation, const LmOptions& options,
                                      const TrainHooks& hooks = {});

// The option checks TrainLm performs (OK or INVALID_ARGUMENT).
absl::Status ValidateLmOptions(const LmOptions& options);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_TRAINLM_H_
