#include "core/train/traingdx.h"

#include <cmath>
#include <optional>
#include <utility>

#include "core/base/status_macros.h"
#include "core/train/early_stopping.h"
#include "core/train/epoch_loop.h"
#include "core/train/objective.h"
#include "core/train/trainer_checks.h"

namespace gyrocomp {

absl::Status ValidateGdxOptions(const GdxOptions& o) {
  GYRO_RETURN_IF_ERROR(CheckEpochOptions(o.epochs, o.max_fail, o.goal));
  GYRO_RETURN_IF_ERROR(CheckNonNegative("lr", o.lr));
  if (!(o.lr_inc >= 1.0) || !std::isfinite(o.lr_inc))
    return OptionError("lr_inc", o.lr_inc, ">= 1");
  if (!(o.lr_dec >= 0.0 && o.lr_dec <= 1.0)) return OptionError("lr_dec", o.lr_dec, "in [0, 1]");
  if (!(o.max_perf_inc >= 1.0) || !std::isfinite(o.max_perf_inc))
    return OptionError("max_perf_inc", o.max_perf_inc, ">= 1");
  if (!(o.mc >= 0.0 && o.mc <= 1.0)) return OptionError("mc", o.mc, "in [0, 1]");
  GYRO_RETURN_IF_ERROR(CheckNonNegative("min_grad", o.min_grad));
  return CheckNonNegative("weight_decay", o.weight_decay);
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

  const StopCriteria criteria{options.epochs, options.goal, options.min_grad};
  StopReason stop = StopReason::kMaxEpochs;
  int epoch = 0;
  for (;; ++epoch) {
    GYRO_RETURN_IF_ERROR(CheckCancelled(hooks, "traingdx", epoch));
    const double gradient_norm = gradient.norm();
    const std::optional<StopReason> stopping =
        StopTest(criteria, epoch, perf, gradient_norm, early);
    ReportEpoch(hooks, epoch,
                EpochReport{.train_perf = perf,
                            .gradient_norm = gradient_norm,
                            .learning_rate = lr,
                            .step_accepted = accepted},
                early, net);
    if (stopping.has_value()) {
      stop = *stopping;
      break;
    }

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

  return BestResult(std::move(net), stop, epoch, early, gradient.norm());
}

}  // namespace gyrocomp
