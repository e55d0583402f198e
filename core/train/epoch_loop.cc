#include "core/train/epoch_loop.h"

#include <utility>

#include "absl/strings/str_cat.h"

namespace gyrocomp {

absl::Status CheckCancelled(const TrainHooks& hooks, absl::string_view trainer, int epoch) {
  if (hooks.cancelled && hooks.cancelled()) {
    return absl::CancelledError(absl::StrCat(trainer, " cancelled at epoch ", epoch));
  }
  return absl::OkStatus();
}

std::optional<StopReason> StopTest(const StopCriteria& criteria, int epoch, double perf,
                                   double gradient_norm, const EarlyStopping& early, bool own_stop,
                                   StopReason own_reason) {
  if (perf <= criteria.goal) return StopReason::kGoal;
  if (epoch == criteria.epochs) return StopReason::kMaxEpochs;
  if (gradient_norm <= criteria.min_grad) return StopReason::kMinGrad;
  if (own_stop) return own_reason;
  if (early.ShouldStop()) return StopReason::kValidation;
  return std::nullopt;
}

void ReportEpoch(const TrainHooks& hooks, int epoch, EpochReport report, const EarlyStopping& early,
                 const Network& net) {
  if (!hooks.on_epoch) return;
  report.epoch = epoch;
  report.validation_perf = early.validation_perf();
  report.validation_failures = early.failures();
  report.params = &net.params();
  hooks.on_epoch(report);
}

TrainerResult BestResult(Network net, StopReason stop, int epochs, const EarlyStopping& early,
                         double gradient_norm) {
  net.set_params(early.best_params());
  return TrainerResult{
      .network = std::move(net),
      .stop_reason = stop,
      .epochs = epochs,
      .best_epoch = early.best_epoch(),
      .train_perf = early.best_train_perf(),
      .validation_perf = early.best_validation_perf(),
      .has_validation = early.has_validation(),
      .gradient_norm = gradient_norm,
  };
}

}  // namespace gyrocomp
