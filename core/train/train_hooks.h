#ifndef GYROCOMP_CORE_TRAIN_TRAIN_HOOKS_H_
#define GYROCOMP_CORE_TRAIN_TRAIN_HOOKS_H_

#include <functional>

#include "Eigen/Core"

namespace gyrocomp {

// State of an iterative trainer at the top of one epoch (MATLAB's training
// record row), passed to TrainHooks::on_epoch.
struct EpochReport {
  int epoch = 0;                 // steps taken so far; 0 is the initial state
  double train_perf = 0.0;       // objective (objective.h) on the training set
  double validation_perf = 0.0;  // mse on the validation set; 0 without one
  double gradient_norm = 0.0;    // ||d perf / d p||_2 at the current point
  double learning_rate = 0.0;    // traingdx: lr for the next step; else 0
  double mu = 0.0;               // trainlm: mu for the next step; else 0
  int validation_failures = 0;   // epochs since the best validation perf
  // Whether the step that led here was taken (false: traingdx rejected it
  // because perf grew by more than max_perf_inc, or trainlm found no mu that
  // lowered perf). true for epoch 0.
  bool step_accepted = true;
  // The current parameters (flat layout, network.h). Valid only during the
  // callback.
  const Eigen::VectorXd* params = nullptr;
};

// Observation and cancellation for a training run. Both members may be empty.
// They are called on the training thread, once per epoch, and must be cheap.
struct TrainHooks {
  // Called for every epoch from 0 to the last (including the one at which
  // training stops).
  std::function<void(const EpochReport&)> on_epoch;
  // Polled at the top of every epoch; returning true makes the trainer
  // return a CANCELLED status (no result: a cancelled run is discarded, as
  // MATLAB's "user cancel" restores the original network).
  std::function<bool()> cancelled;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_TRAIN_HOOKS_H_
