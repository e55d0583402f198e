#include "core/train/objective.h"

#include "core/nn/derivatives.h"

namespace gyrocomp {

double Perf(const Network& net, const Dataset& data, double weight_decay,
            double stop_above) {
  // perf >= mse, so stopping the mse at stop_above is safe for perf too.
  const double mse = MeanSquaredError(net, data.x, data.y, stop_above);
  if (weight_decay == 0.0) return mse;
  return mse + weight_decay * net.params().squaredNorm() / net.num_params();
}

double PerfGradient(const Network& net, const Dataset& data,
                    double weight_decay, Eigen::VectorXd* gradient) {
  const double mse = MeanSquaredErrorGradient(net, data.x, data.y, gradient);
  if (weight_decay == 0.0) return mse;
  const double scale = weight_decay / net.num_params();
  *gradient += (2.0 * scale) * net.params();
  return mse + scale * net.params().squaredNorm();
}

}  // namespace gyrocomp
