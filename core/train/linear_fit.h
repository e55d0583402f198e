#ifndef GYROCOMP_CORE_TRAIN_LINEAR_FIT_H_
#define GYROCOMP_CORE_TRAIN_LINEAR_FIT_H_

#include "absl/status/statusor.h"
#include "core/nn/network.h"
#include "core/train/dataset.h"
#include "core/train/train_result.h"

namespace gyrocomp {

// Linear least squares (the prior-art baseline) as a {num_inputs, 1}
// Network, so the rest of the code treats it like any other network:
//   yhat = w'x + b,  minimising  perf = (1/N) sum (yhat_i - y_i)^2
//                                      + weight_decay * (|w|^2 + b^2) / P
// (the objective of objective.h, P = num_inputs + 1). Solved in closed form
// by column-pivoting Householder QR of [x' 1] (with sqrt(N weight_decay / P) I
// rows appended when weight_decay > 0), not by the normal equations, so the
// coefficients are accurate to ~cond([x' 1]) * 1e-16.
//
// Errors: INVALID_ARGUMENT when the data set has fewer samples than
// parameters, weight_decay is negative or not finite, or (weight_decay = 0)
// the inputs plus a constant are linearly dependent (e.g. a constant input).
// Deterministic; reentrant.
absl::StatusOr<Network> FitLinear(const Dataset& data, double weight_decay = 0.0);

// FitLinear packaged like the iterative trainers' results:
// stop_reason = kClosedForm, epochs = 0, train_perf and (when `validation`
// is non-null and non-empty) validation_perf of the fitted network.
absl::StatusOr<TrainerResult> TrainLinear(const Dataset& train, const Dataset* validation,
                                          double weight_decay = 0.0);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_LINEAR_FIT_H_
