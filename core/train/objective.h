#ifndef GYROCOMP_CORE_TRAIN_OBJECTIVE_H_
#define GYROCOMP_CORE_TRAIN_OBJECTIVE_H_

#include <limits>

#include "Eigen/Core"
#include "core/nn/network.h"
#include "core/train/dataset.h"

namespace gyrocomp {

// The performance every trainer minimises ("perf" in MATLAB's terms), with P
// the number of parameters (weights and biases) and N the number of samples:
//
//   perf(p) = (1/N) sum_i (yhat_i - y_i)^2  +  weight_decay * (1/P) sum_j p_j^2
//
// With weight_decay = 0 (the default everywhere) this is MATLAB's mse. The
// penalty is the mean squared parameter, like MATLAB's msw, but added to the
// data term rather than mixed with it ((1 - r) mse + r msw), so the data term
// keeps its scale. Validation and test errors are always the plain mse.
//
// REQUIRES (all functions): shapes checked by ValidateDatasetShape, N >= 1,
// weight_decay >= 0. Deterministic; reentrant.

// With stop_above finite, evaluation may stop early once perf certainly
// exceeds it (see MeanSquaredError): a result <= stop_above is the exact
// perf; a result > stop_above only means perf > stop_above.
double Perf(const Network& net, const Dataset& data, double weight_decay,
            double stop_above = std::numeric_limits<double>::infinity());

// The penalty term alone: weight_decay * |p|^2 / P (exactly 0 when
// weight_decay is 0). Perf() = mse + WeightPenalty().
double WeightPenalty(const Network& net, double weight_decay);

// Returns perf and sets *gradient to d perf / d p
//   = (2/N) J'e + 2 weight_decay p / P.
double PerfGradient(const Network& net, const Dataset& data, double weight_decay,
                    Eigen::VectorXd* gradient);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_OBJECTIVE_H_
