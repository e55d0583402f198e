#ifndef GYROCOMP_CORE_TRAIN_EPOCH_LOOP_H_
#define GYROCOMP_CORE_TRAIN_EPOCH_LOOP_H_

#include <optional>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"
#include "core/nn/network.h"
#include "core/train/early_stopping.h"
#include "core/train/train_hooks.h"
#include "core/train/train_result.h"

namespace gyrocomp {

// The bookkeeping around the steps that the iterative trainers (TrainGdx,
// TrainLm) share: the cancellation poll and the stop test at the top of an
// epoch, the epoch report, and the result built from the best network.
// Thread safety: free functions, reentrant; hooks run on the calling thread.

// The stopping rules both trainers' options have (fields of the same names
// and meanings in GdxOptions and LmOptions).
struct StopCriteria {
  int epochs = 0;         // the epoch limit
  double goal = 0.0;      // stop when training perf <= goal
  double min_grad = 0.0;  // stop when ||d perf / d p|| <= min_grad
};

// CANCELLED "<trainer> cancelled at epoch <epoch>" when hooks.cancelled is
// set and returns true; OK otherwise.
absl::Status CheckCancelled(const TrainHooks& hooks, absl::string_view trainer, int epoch);

// The stop test at the top of `epoch`, in MATLAB's order: goal, epoch limit,
// min_grad, then the trainer's own test (`own_stop` true stops with
// `own_reason`, e.g. trainlm's mu >= mu_max), then validation
// (early.ShouldStop()). nullopt: take another step.
std::optional<StopReason> StopTest(const StopCriteria& criteria, int epoch, double perf,
                                   double gradient_norm, const EarlyStopping& early,
                                   bool own_stop = false,
                                   StopReason own_reason = StopReason::kMaxEpochs);

// Calls hooks.on_epoch (when set) with the state at the top of `epoch`:
// `report` as filled by the trainer (train_perf, gradient_norm,
// learning_rate, mu, step_accepted) plus epoch, the validation fields from
// `early` and the parameters of `net`.
void ReportEpoch(const TrainHooks& hooks, int epoch, EpochReport report, const EarlyStopping& early,
                 const Network& net);

// MATLAB's best_net as the run's result: `net` with early.best_params(),
// the best epoch's perfs, `stop`, `epochs` steps and the last epoch's
// gradient norm.
TrainerResult BestResult(Network net, StopReason stop, int epochs, const EarlyStopping& early,
                         double gradient_norm);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_EPOCH_LOOP_H_
