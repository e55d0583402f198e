#ifndef GYROCOMP_CORE_NN_DERIVATIVES_H_
#define GYROCOMP_CORE_NN_DERIVATIVES_H_

#include <cstddef>
#include <limits>
#include <vector>

#include "Eigen/Core"
#include "core/nn/network.h"

namespace gyrocomp {

// Error measures of a network's first output on a data set and their
// derivatives with respect to the flat parameter vector (layout in
// network.h), computed by backpropagation over blocks of samples.
//
// Notation: x is num_inputs x N (one column per sample), y has N entries,
// yhat_i = net.Forward(x.col(i)) (bit-identical), residual e_i = yhat_i - y_i,
// J is the N x P Jacobian J(i, p) = d e_i / d p = d yhat_i / d p.
//
// Every function REQUIRES x.rows() == net.num_inputs(), y.size() == x.cols()
// (where y is taken) and N >= 1; shapes are validated by the trainers'
// factories, not here. Results are deterministic: the same inputs give the
// same bits (fixed block size and summation order, no threads).
//
// Thread safety: reentrant; each call owns its workspace.

// mse = (1/N) sum_i e_i^2.
//
// stop_above lets a caller that only needs to know whether mse <= a bound
// skip the rest of the data once the answer is known: when the running
// value sum_{i<n} e_i^2 / N (a lower bound of mse: the sum only grows, and
// rounding is monotone) exceeds stop_above after some block, that value is
// returned. So a result <= stop_above is always the exact mse, and a result
// > stop_above means mse > stop_above. Either way it is deterministic.
double MeanSquaredError(const Network& net, const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                        double stop_above = std::numeric_limits<double>::infinity());

// Returns mse as above and sets *gradient (resized to P) to
//   d mse / d p = (2/N) J' e.
double MeanSquaredErrorGradient(const Network& net, const Eigen::MatrixXd& x,
                                const Eigen::VectorXd& y, Eigen::VectorXd* gradient);

// The full N x P Jacobian J of the residuals (equivalently of the outputs).
Eigen::MatrixXd ResidualJacobian(const Network& net, const Eigen::MatrixXd& x);

// The Gauss-Newton pieces Levenberg-Marquardt needs, accumulated block by
// block without materialising J: *jtj = J'J (P x P, both triangles filled),
// *jte = J'e (P). Returns sse = sum_i e_i^2.
double NormalEquations(const Network& net, const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                       Eigen::MatrixXd* jtj, Eigen::VectorXd* jte);

// MeanSquaredError and NormalEquations over one fixed data set, for a
// trainer's inner loop. The forward state of the last complete
// MeanSquaredError() pass is kept, and NormalEquations() at the same
// parameters (compared bit for bit) reuses it instead of running the forward
// pass again: Levenberg-Marquardt evaluates a trial, accepts it and then
// needs J'J there. Results are bit-identical to the free functions.
//
// Memory: N x (sum of layer sizes) doubles while caching. Above
// kMaxCachedValues nothing is kept and every call runs the forward pass.
//
// Thread safety: not thread-safe (holds the cache); one per training run.
// x and y are referenced, not copied, and must outlive the object.
class CachedPasses {
 public:
  static constexpr std::size_t kMaxCachedValues = std::size_t{1} << 23;  // 64 MB

  // REQUIRES: y.size() == x.cols() >= 1.
  CachedPasses(const Eigen::MatrixXd& x, const Eigen::VectorXd& y);

  // As the free MeanSquaredError(net, x, y, stop_above). Keeps the forward
  // state when the pass completes.
  double MeanSquaredError(const Network& net,
                          double stop_above = std::numeric_limits<double>::infinity());

  // As the free NormalEquations(net, x, y, jtj, jte).
  double NormalEquations(const Network& net, Eigen::MatrixXd* jtj, Eigen::VectorXd* jte);

 private:
  const Eigen::MatrixXd& x_;
  const Eigen::VectorXd& y_;
  bool cache_valid_ = false;
  std::vector<int> cached_shape_;
  Eigen::VectorXd cached_params_;
  std::vector<double> cache_;  // per block: BlockEvaluator::state_size()
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_NN_DERIVATIVES_H_
