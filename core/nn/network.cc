#include "core/nn/network.h"

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "core/nn/activation.h"
#include "core/nn/block_evaluator.h"
#include "core/nn/uniform_random.h"

namespace gyrocomp {
namespace {

int CountParams(const std::vector<int>& sizes) {
  int n = 0;
  for (std::size_t l = 1; l < sizes.size(); ++l) {
    n += sizes[l] * sizes[l - 1] + sizes[l];
  }
  return n;
}

}  // namespace

Network::Network(std::vector<int> layer_sizes)
    : layer_sizes_(std::move(layer_sizes)),
      params_(Eigen::VectorXd::Zero(CountParams(layer_sizes_))) {}

absl::StatusOr<Network> Network::Create(std::vector<int> layer_sizes) {
  if (layer_sizes.size() < 2) {
    return absl::InvalidArgumentError(
        absl::StrCat("a network needs at least 2 layers (inputs and outputs), "
                     "got ",
                     layer_sizes.size()));
  }
  for (std::size_t l = 0; l < layer_sizes.size(); ++l) {
    if (layer_sizes[l] < 1 || layer_sizes[l] > kMaxWidth) {
      return absl::InvalidArgumentError(absl::StrCat("layer ", l, " has size ", layer_sizes[l],
                                                     "; sizes must be in [1, ", kMaxWidth, "]"));
    }
  }
  return Network(std::move(layer_sizes));
}

absl::StatusOr<Network> Network::CreateRandom(std::vector<int> layer_sizes, std::uint64_t seed) {
  absl::StatusOr<Network> net = Create(std::move(layer_sizes));
  if (!net.ok()) return net.status();
  // Parameters are drawn in flat-layout order, so the draw sequence (and so
  // the weights) is fixed by the seed and the shape alone.
  SplitMix64 random(seed);
  for (Eigen::Index i = 0; i < net->params_.size(); ++i) {
    net->params_[i] = random.NextSymmetricUnit();
  }
  return net;
}

void Network::set_params(const Eigen::VectorXd& p) {
  assert(p.size() == params_.size());
  params_ = p;
}

double Network::Forward(std::span<const double> x) const {
  assert(static_cast<int>(x.size()) == num_inputs());
  double buffer_a[kMaxWidth];
  double buffer_b[kMaxWidth];
  double* in = buffer_a;
  double* out = buffer_b;
  for (int k = 0; k < num_inputs(); ++k) in[k] = x[k];

  // Layer l: a_l = act(W_l a_{l-1} + b_l), act = tanh for hidden layers and
  // identity for the output. The order of operations here is the contract
  // BlockEvaluator::Forward reproduces lane by lane.
  const double* p = params_.data();
  const int num_layers = static_cast<int>(layer_sizes_.size()) - 1;
  for (int l = 1; l <= num_layers; ++l) {
    const int n_in = layer_sizes_[l - 1];
    const int n_out = layer_sizes_[l];
    const double* w = p;
    const double* b = p + static_cast<std::ptrdiff_t>(n_out) * n_in;
    for (int j = 0; j < n_out; ++j) {
      double z = b[j];
      for (int k = 0; k < n_in; ++k) z += w[j + k * n_out] * in[k];
      out[j] = z;
    }
    // A separate pass so the independent tanh evaluations overlap (and
    // vectorise) instead of running one long dependency chain per neuron.
    if (l < num_layers) {
      for (int j = 0; j < n_out; ++j) out[j] = Tanh(out[j]);
    }
    p = b + n_out;
    std::swap(in, out);
  }
  return in[0];
}

Eigen::VectorXd Network::ForwardBatch(const Eigen::MatrixXd& x) const {
  assert(x.rows() == num_inputs());
  const Eigen::Index n = x.cols();
  Eigen::VectorXd y(n);
  if (n == 0) return y;
  BlockEvaluator evaluator(*this);
  constexpr int kB = BlockEvaluator::kBlockSize;
  for (Eigen::Index first = 0; first < n; first += kB) {
    const int count = static_cast<int>(std::min<Eigen::Index>(kB, n - first));
    evaluator.Forward(x, first, count);
    const double* out = evaluator.outputs();
    for (int s = 0; s < count; ++s) y[first + s] = out[s];
  }
  return y;
}

}  // namespace gyrocomp
