#include "core/train/traingdx.h"

#include <cmath>
#include <utility>

#include "absl/strings/str_cat.h"
#include "core/train/early_stopping.h"
#include "core/train/objective.h"
#include "core/train/trainer_checks.h"

namespace gyrocomp {

absl::Status ValidateGdxOptions(const GdxOptions& o) {
  if (o.epochs < 0) return OptionError("epochs", o.epochs, ">= 0");
  if (o.max_fail < 1) return OptionError("max_fail", o.max_fail, ">= 1");
  if (!(o.goal >= 0.0) || !std::isfinite(o.goal)) return OptionError("goal", o.goal, ">= 0");
  if (!(o.lr >= 0.0) || !std::isfinite(o.lr)) return OptionError("lr", o.lr, ">= 0");
  if (!(o.lr_inc >= 1.0) || !std::isfinite(o.lr_inc))
    return OptionError("lr_inc", o.lr_inc, ">= 1");
  if (!(o.lr_dec >= 0.0 && o.lr_dec <= 1.0)) return OptionError("lr_dec", o.lr_dec, "in [0, 1]");
  if (!(o.max_perf_inc >= 1.0) || !std::isfinite(o.max_perf_inc))
    return OptionError("max_perf_inc", o.max_perf_inc, ">= 1");
  if (!(o.mc >= 0.0 && o.mc <= 1.0)) return OptionError("mc", o.mc, "in [0, 1]");
  if (!(o.min_grad >= 0.0) || !std::isfinite(o.min_grad))
    return OptionError("min_grad", o.min_grad, ">= 0");
  if (!(o.weight_decay >= 0.0) || !std::isfinite(o.weight_decay))
    return OptionError("weight_decay", o.weight_decay, ">= 0");
  return absl::OkStatus();
}

absl::StatusOr<TrainerResult> TrainGdx(const Network& initial, const Dataset& train,
                                       const Dataset* validation, const GdxOptions& options,
                                       const TrainHooks& hooks) {
  if (absl::Status s = ValidateGdxOptions(options); !s.ok()) return s;
  if (absl::Status s = CheckTrainerInputs(initial, train, validation); !s.ok()) {
    return s;
  }

  Network net = initial;
  Network trial = initial;
  Eigen::VectorXd gradient;  // d perf / d p at net
  double perf = PerfGradient(net, train, options.weight_decay, &gradient);
  if (!std::isfinite(perf)) {
    return absl::InvalidArgumentError(
        "initial training perf is not finite; check the data and weights");
  }
  Eigen::VectorXd trial_gradient;
  Eigen::VectorXd step = Eigen::VectorXd::Zero(net.num_params());  // dX
  double lr = options.lr;
  bool drop_momentum = true;  // first step, and the step after a rejection
  bool accepted = true;
  EarlyStopping early(validation, options.max_fail);
  early.Observe(0, net, perf, /*params_changed=*/true);

  StopReason stop = StopReason::kMaxEpochs;
  int epoch = 0;
  for (;; ++epoch) {
    if (hooks.cancelled && hooks.cancelled()) {
      return absl::CancelledError(absl::StrCat("traingdx cancelled at epoch ", epoch));
    }
    const double gradient_norm = gradient.norm();
    bool stopping = true;
    if (perf <= options.goal) {
      stop = StopReason::kGoal;
    } else if (epoch == options.epochs) {
      stop = StopReason::kMaxEpochs;
    } else if (gradient_norm <= options.min_grad) {
      stop = StopReason::kMinGrad;
    } else if (early.ShouldStop()) {
      stop = StopReason::kValidation;
    } else {
      stopping = false;
    }
    if (hooks.on_epoch) {
      hooks.on_epoch(EpochReport{
          .epoch = epoch,
          .train_perf = perf,
          .validation_perf = early.validation_perf(),
          .gradient_norm = gradient_norm,
          .learning_rate = lr,
          .mu = 0.0,
          .validation_failures = early.failures(),
          .step_accepted = accepted,
          .params = &net.params(),
      });
    }
    if (stopping) break;

    // dX = mc dX + (1 - mc) lr gX, gX = -gradient.
    const double mc = drop_momentum ? 0.0 : options.mc;
    step = mc * step - ((1.0 - mc) * lr) * gradient;
    trial.set_params(net.params() + step);
    const double trial_perf = PerfGradient(trial, train, options.weight_decay, &trial_gradient);
    if (!std::isfinite(trial_perf) || trial_perf / perf > options.max_perf_inc) {
      lr *= options.lr_dec;
      drop_momentum = true;
      accepted = false;
    } else {
      if (trial_perf < perf) lr *= options.lr_inc;
      std::swap(net, trial);
      gradient.swap(trial_gradient);
      perf = trial_perf;
      drop_momentum = false;
      accepted = true;
    }
    early.Observe(epoch + 1, net, perf, accepted);
  }

  net.set_params(early.best_params());
  return TrainerResult{
      .network = std::move(net),
      .stop_reason = stop,
      .epochs = epoch,
      .best_epoch = early.best_epoch(),
      .train_perf = early.best_train_perf(),
      .validation_perf = early.best_validation_perf(),
      .has_validation = early.has_validation(),
      .gradient_norm = gradient.norm(),
  };
}

}  // namespace gyrocomp
