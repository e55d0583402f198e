#ifndef GYROCOMP_CORE_NN_BLOCK_EVALUATOR_H_
#define GYROCOMP_CORE_NN_BLOCK_EVALUATOR_H_

#include <algorithm>
#include <cstddef>
#include <vector>

#include "Eigen/Core"
#include "core/nn/network.h"

namespace gyrocomp {

// The batched engine behind Network::ForwardBatch and the derivatives in
// core/nn/derivatives.h. Samples are processed in blocks of kBlockSize laid
// out structure-of-arrays (one row of kBlockSize lanes per neuron), so the
// inner loops run over samples and vectorise, while every lane performs
// exactly the operations of Network::Forward in the same order: outputs are
// bit-identical to Forward() on the same column.
//
// All kBlockSize lanes are always computed (fixed trip counts); lanes past
// `count` in a short last block hold stale values and must be ignored.
//
// Thread safety: an instance owns mutable workspace; use one per thread. The
// Network must outlive it and must not change while it is in use.
//
// Memory: the activations (kBlockSize doubles per neuron, inputs included)
// are sized in the constructor; the same again for the derivatives is
// allocated by the first OutputJacobian() call, so a forward-only evaluator
// (a Compensate stream's) holds half.
class BlockEvaluator {
 public:
  static constexpr int kBlockSize = 64;

  // Sizes the forward workspace for `net`'s shape.
  explicit BlockEvaluator(const Network& net);

  // Evaluates `net` from now on, in the same workspace: the members of an
  // ensemble can share one evaluator. Does not allocate.
  // REQUIRES: net.layer_sizes() equals the current network's.
  void Bind(const Network& net);

  // Loads samples [first, first + count) (columns of x) and runs the forward
  // pass, keeping every layer's activations.
  // REQUIRES: x.rows() == net.num_inputs(), 0 < count <= kBlockSize,
  // first + count <= x.cols().
  void Forward(const Eigen::MatrixXd& x, Eigen::Index first, int count);

  // First network output per lane, after Forward(): kBlockSize values.
  const double* outputs() const { return Activations(num_layers_); }

  // The complete forward state of the current block (every layer's lanes),
  // to save after Forward() and restore later instead of recomputing it.
  std::size_t state_size() const { return activations_.size(); }
  void SaveState(double* out) const { std::copy(activations_.begin(), activations_.end(), out); }
  void RestoreState(const double* in) {
    std::copy(in, in + activations_.size(), activations_.begin());
  }

  // Derivative of the first output with respect to every parameter, per lane:
  // jacobian(s, p) = d yhat_s / d p for the block of the last Forward().
  // REQUIRES: jacobian is kBlockSize x net.num_params().
  void OutputJacobian(Eigen::MatrixXd* jacobian);

 private:
  // Forward's body, built for AVX2 and for the baseline and picked at load
  // time. Kept apart from Forward so that callers in other files call an
  // ordinary function: clang 14 names the dispatcher of a function with
  // target_clones differently in other translation units, and the link
  // fails.
  void ForwardLanes(const Eigen::MatrixXd& x, Eigen::Index first, int count);

  const double* Activations(int layer) const {
    return activations_.data() + static_cast<std::ptrdiff_t>(row_offset_[layer]) * kBlockSize;
  }
  double* Activations(int layer) {
    return activations_.data() + static_cast<std::ptrdiff_t>(row_offset_[layer]) * kBlockSize;
  }
  double* Deltas(int layer) {
    return deltas_.data() + static_cast<std::ptrdiff_t>(row_offset_[layer]) * kBlockSize;
  }

  const Network* net_;
  int num_layers_;                   // layers after the input, L
  std::vector<int> row_offset_;      // first row of layer l; size L + 2
  std::vector<int> param_offset_;    // first parameter of W_l; size L + 1
  std::vector<double> activations_;  // rows x kBlockSize, layers 0..L
  std::vector<double> deltas_;       // d yhat / d z, same shape; lazily
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_NN_BLOCK_EVALUATOR_H_
