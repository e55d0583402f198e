#ifndef GYROCOMP_CORE_TRAIN_EARLY_STOPPING_H_
#define GYROCOMP_CORE_TRAIN_EARLY_STOPPING_H_

#include "Eigen/Core"
#include "core/nn/network.h"
#include "core/train/dataset.h"

namespace gyrocomp {

// MATLAB's best-network and validation-failure bookkeeping, shared by the
// iterative trainers (traingdx.m / trainlm.m):
//   with validation:    vperf < best_vperf -> best = current, fails = 0;
//                       vperf > best_vperf -> fails += 1  (equal: neither);
//   without validation: perf < best_perf   -> best = current.
// Training stops with StopReason::kValidation once fails >= max_fail. The
// count is of epochs since the last improvement, and it also grows on epochs
// whose step was rejected (same parameters, not the best), as in MATLAB.
//
// Thread safety: not thread-safe; one per training run.
class EarlyStopping {
 public:
  // `validation` may be null or empty (no validation); if not, it must
  // outlive this object and have the network's input count.
  EarlyStopping(const Dataset* validation, int max_fail);

  bool has_validation() const { return validation_ != nullptr; }

  // Records the state after `epoch` steps (call with epoch 0 first). When
  // params_changed is false the previous validation perf is reused instead
  // of re-evaluating identical parameters.
  void Observe(int epoch, const Network& net, double train_perf, bool params_changed);

  bool ShouldStop() const { return has_validation() && failures_ >= max_fail_; }
  int failures() const { return failures_; }
  double validation_perf() const { return validation_perf_; }

  const Eigen::VectorXd& best_params() const { return best_params_; }
  int best_epoch() const { return best_epoch_; }
  double best_train_perf() const { return best_train_perf_; }
  double best_validation_perf() const { return best_validation_perf_; }

 private:
  const Dataset* validation_;
  int max_fail_;
  bool observed_ = false;
  int failures_ = 0;
  double validation_perf_ = 0.0;
  Eigen::VectorXd best_params_;
  int best_epoch_ = 0;
  double best_train_perf_ = 0.0;
  double best_validation_perf_ = 0.0;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_EARLY_STOPPING_H_
