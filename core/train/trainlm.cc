#include "core/train/trainlm.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "Eigen/Cholesky"
#include "core/base/status_macros.h"
#include "core/nn/derivatives.h"
#include "core/train/early_stopping.h"
#include "core/train/epoch_loop.h"
#include "core/train/objective.h"
#include "core/train/trainer_checks.h"

namespace gyrocomp {
namespace {

// MATLAB's floor for mu after a successful step.
constexpr double kMinMu = 1e-20;

// The Gauss-Newton system at the current parameters, for S(p) = N perf(p)
// = sum e^2 + c |p|^2:  H = J'J + c I,  half_gradient = J'e + c p.
struct LmSystem {
  Eigen::MatrixXd hessian;
  Eigen::VectorXd half_gradient;
  double perf = 0.0;
  double gradient_norm = 0.0;  // ||d perf / d p|| = (2/N) ||half_gradient||
};

// `passes` reuses the forward pass of an accepted trial at `net`.
LmSystem BuildSystem(const Network& net, Eigen::Index num_samples, double weight_decay,
                     CachedPasses* passes) {
  LmSystem sys;
  const double n = static_cast<double>(num_samples);
  const double sse = passes->NormalEquations(net, &sys.hessian, &sys.half_gradient);
  // The same expression as Perf(): mse + penalty, mse = sse / N.
  sys.perf = sse / n + WeightPenalty(net, weight_decay);
  if (weight_decay != 0.0) {
    const double c = n * weight_decay / net.num_params();
    sys.hessian.diagonal().array() += c;
    sys.half_gradient += c * net.params();
  }
  sys.gradient_norm = (2.0 / n) * sys.half_gradient.norm();
  return sys;
}

}  // namespace

absl::Status ValidateLmOptions(const LmOptions& o) {
  GYRO_RETURN_IF_ERROR(CheckEpochOptions(o.epochs, o.max_fail, o.goal));
  GYRO_RETURN_IF_ERROR(CheckNonNegative("min_grad", o.min_grad));
  if (!(o.mu > 0.0) || !std::isfinite(o.mu)) return OptionError("mu", o.mu, "> 0");
  if (!(o.mu_dec > 0.0 && o.mu_dec <= 1.0)) return OptionError("mu_dec", o.mu_dec, "in (0, 1]");
  // mu_inc = 1 would retry the same failed step forever.
  if (!(o.mu_inc > 1.0) || !std::isfinite(o.mu_inc)) return OptionError("mu_inc", o.mu_inc, "> 1");
  if (!(o.mu_max > 0.0) || !std::isfinite(o.mu_max)) return OptionError("mu_max", o.mu_max, "> 0");
  return CheckNonNegative("weight_decay", o.weight_decay);
}

absl::StatusOr<TrainerResult> TrainLm(const Network& initial, const Dataset& train,
                                      const Dataset* validation, const LmOptions& options,
                                      const TrainHooks& hooks) {
  if (absl::Status s = ValidateLmOptions(options); !s.ok()) return s;
  if (absl::Status s = CheckTrainerInputs(initial, train, validation); !s.ok()) {
    return s;
  }

  Network net = initial;
  Network trial = initial;
  CachedPasses passes(train.x, train.y);
  const Eigen::Index n = train.num_samples();
  LmSystem sys = BuildSystem(net, n, options.weight_decay, &passes);
  if (!std::isfinite(sys.perf)) {
    return absl::InvalidArgumentError(
        "initial training perf is not finite; check the data and weights");
  }
  const int p = net.num_params();
  Eigen::MatrixXd damped(p, p);
  Eigen::LLT<Eigen::MatrixXd> cholesky(p);
  double mu = options.mu;
  bool accepted = true;
  EarlyStopping early(validation, options.max_fail);
  early.Observe(0, net, sys.perf, /*params_changed=*/true);

  const StopCriteria criteria{options.epochs, options.goal, options.min_grad};
  StopReason stop = StopReason::kMaxEpochs;
  int epoch = 0;
  for (;; ++epoch) {
    GYRO_RETURN_IF_ERROR(CheckCancelled(hooks, "trainlm", epoch));
    const std::optional<StopReason> stopping =
        StopTest(criteria, epoch, sys.perf, sys.gradient_norm, early,
                 /*own_stop=*/mu >= options.mu_max, StopReason::kMaxMu);
    ReportEpoch(hooks, epoch,
                EpochReport{.train_perf = sys.perf,
                            .gradient_norm = sys.gradient_norm,
                            .mu = mu,
                            .step_accepted = accepted},
                early, net);
    if (stopping.has_value()) {
      stop = *stopping;
      break;
    }

    // Raise mu until a step lowers perf (or mu passes mu_max).
    accepted = false;
    while (mu <= options.mu_max) {
      damped = sys.hessian;
      damped.diagonal().array() += mu;
      cholesky.compute(damped);
      if (cholesky.info() == Eigen::Success) {
        const Eigen::VectorXd step = -cholesky.solve(sys.half_gradient);
        if (step.allFinite()) {
          trial.set_params(net.params() + step);
          // Only "trial_perf < perf?" matters: stop evaluating once the
          // answer is no (the same decision as a full evaluation).
          const double trial_perf =
              passes.MeanSquaredError(trial, sys.perf) + WeightPenalty(trial, options.weight_decay);
          if (trial_perf < sys.perf) {
            std::swap(net, trial);
            mu = std::max(mu * options.mu_dec, kMinMu);
            accepted = true;
            break;
          }
        }
      }
      mu *= options.mu_inc;
    }
    if (accepted) sys = BuildSystem(net, n, options.weight_decay, &passes);
    early.Observe(epoch + 1, net, sys.perf, accepted);
  }

  return BestResult(std::move(net), stop, epoch, early, sys.gradient_norm);
}

}  // namespace gyrocomp
