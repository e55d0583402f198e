#include "core/train/objective.h"

#include "core/nn/derivatives.h"

namespace gyrocomp {

double Perf(const Network& net, const Dataset& data, double weight_decay, double stop_above) {
  // perf >= mse, so stopping the mse at stop_above is safe for perf too.
  return MeanSquaredError(net, data.x, data.y, stop_above) + WeightPenalty(net, weight_decay);
}

double WeightPenalty(const Network& net, double weight_decay) {
  if (weight_decay == 0.0) return 0.0;
  return weight_decay * net.params().squaredNorm() / net.num_params();
}

double PerfGradient(const Network& net, const Dataset& data, double weight_decay,
                    Eigen::VectorXd* gradient) {
  const double mse = MeanSquaredErrorGradient(net, data.x, data.y, gradient);
  if (weight_decay == 0.0) return mse;
  // d/dp (weight_decay |p|^2 / P) = 2 weight_decay p / P.
  *gradient += (2.0 * weight_decay / net.num_params()) * net.params();
  return mse + WeightPenalty(net, weight_decay);
}

}  // namespace gyrocomp
