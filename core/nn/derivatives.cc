#include "core/nn/derivatives.h"

#include <algorithm>
#include <cassert>

#include "core/nn/block_evaluator.h"
#include "core/nn/gram.h"

namespace gyrocomp {
namespace {

constexpr int kB = BlockEvaluator::kBlockSize;

int BlockCount(Eigen::Index n, Eigen::Index first) {
  return static_cast<int>(std::min<Eigen::Index>(kB, n - first));
}

// Residuals of the current block: e_s = yhat_s - y_s for s < count.
void BlockResiduals(const BlockEvaluator& evaluator, const Eigen::VectorXd& y, Eigen::Index first,
                    int count, Eigen::VectorXd* e) {
  const double* out = evaluator.outputs();
  for (int s = 0; s < count; ++s) (*e)[s] = out[s] - y[first + s];
}

// J'J, J'e and sse accumulated block by block from an evaluator holding the
// block's forward state.
class NormalEquationsAccumulator {
 public:
  NormalEquationsAccumulator(const Network& net, Eigen::MatrixXd* jtj, Eigen::VectorXd* jte)
      : p_(net.num_params()), jac_(kB, p_), e_(kB), jtj_(jtj), jte_(jte) {
    jtj_->setZero(p_, p_);
    jte_->setZero(p_);
  }

  void Add(BlockEvaluator* evaluator, const Eigen::VectorXd& y, Eigen::Index first, int count) {
    BlockResiduals(*evaluator, y, first, count, &e_);
    evaluator->OutputJacobian(&jac_);
    sse_ += e_.head(count).squaredNorm();
    jte_->noalias() += jac_.topRows(count).transpose() * e_.head(count);
    // J'J += Jb' Jb over all kB rows (lower triangle; mirrored in Finish).
    // Stale lanes of a short last block are zeroed so they add nothing.
    if (count < kB) jac_.bottomRows(kB - count).setZero();
    AddLowerGram(jac_.data(), kB, p_, jtj_->data());
  }

  // Fills the upper triangle; returns sse.
  double Finish() {
    jtj_->triangularView<Eigen::StrictlyUpper>() = jtj_->transpose();
    return sse_;
  }

 private:
  int p_;
  Eigen::MatrixXd jac_;
  Eigen::VectorXd e_;
  Eigen::MatrixXd* jtj_;
  Eigen::VectorXd* jte_;
  double sse_ = 0.0;
};

}  // namespace

double MeanSquaredError(const Network& net, const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                        double stop_above) {
  assert(y.size() == x.cols() && x.cols() > 0);
  const Eigen::Index n = x.cols();
  const double n_double = static_cast<double>(n);
  BlockEvaluator evaluator(net);
  Eigen::VectorXd e(kB);
  double sse = 0.0;
  for (Eigen::Index first = 0; first < n; first += kB) {
    const int count = BlockCount(n, first);
    evaluator.Forward(x, first, count);
    BlockResiduals(evaluator, y, first, count, &e);
    sse += e.head(count).squaredNorm();
    // Running lower bound of the mse (see the header); the same division as
    // the final one, so a complete pass returns the same bits either way.
    if (sse / n_double > stop_above) return sse / n_double;
  }
  return sse / static_cast<double>(n);
}

double MeanSquaredErrorGradient(const Network& net, const Eigen::MatrixXd& x,
                                const Eigen::VectorXd& y, Eigen::VectorXd* gradient) {
  assert(y.size() == x.cols() && x.cols() > 0);
  const Eigen::Index n = x.cols();
  BlockEvaluator evaluator(net);
  Eigen::MatrixXd jac(kB, net.num_params());
  Eigen::VectorXd e(kB);
  Eigen::VectorXd jte = Eigen::VectorXd::Zero(net.num_params());
  double sse = 0.0;
  for (Eigen::Index first = 0; first < n; first += kB) {
    const int count = BlockCount(n, first);
    evaluator.Forward(x, first, count);
    BlockResiduals(evaluator, y, first, count, &e);
    evaluator.OutputJacobian(&jac);
    sse += e.head(count).squaredNorm();
    jte.noalias() += jac.topRows(count).transpose() * e.head(count);
  }
  // d/dp (1/N) sum e^2 = (2/N) sum e de/dp = (2/N) J'e.
  *gradient = (2.0 / static_cast<double>(n)) * jte;
  return sse / static_cast<double>(n);
}

Eigen::MatrixXd ResidualJacobian(const Network& net, const Eigen::MatrixXd& x) {
  assert(x.rows() == net.num_inputs());
  const Eigen::Index n = x.cols();
  Eigen::MatrixXd full(n, net.num_params());
  BlockEvaluator evaluator(net);
  Eigen::MatrixXd jac(kB, net.num_params());
  for (Eigen::Index first = 0; first < n; first += kB) {
    const int count = BlockCount(n, first);
    evaluator.Forward(x, first, count);
    evaluator.OutputJacobian(&jac);
    full.middleRows(first, count) = jac.topRows(count);
  }
  return full;
}

double NormalEquations(const Network& net, const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                       Eigen::MatrixXd* jtj, Eigen::VectorXd* jte) {
  assert(y.size() == x.cols() && x.cols() > 0);
  const Eigen::Index n = x.cols();
  BlockEvaluator evaluator(net);
  NormalEquationsAccumulator acc(net, jtj, jte);
  for (Eigen::Index first = 0; first < n; first += kB) {
    const int count = BlockCount(n, first);
    evaluator.Forward(x, first, count);
    acc.Add(&evaluator, y, first, count);
  }
  return acc.Finish();
}

CachedPasses::CachedPasses(const Eigen::MatrixXd& x, const Eigen::VectorXd& y) : x_(x), y_(y) {
  assert(y.size() == x.cols() && x.cols() > 0);
}

double CachedPasses::MeanSquaredError(const Network& net, double stop_above) {
  const Eigen::Index n = x_.cols();
  const double n_double = static_cast<double>(n);
  BlockEvaluator evaluator(net);
  const std::size_t state = evaluator.state_size();
  const std::size_t blocks = static_cast<std::size_t>((n + kB - 1) / kB);
  const bool keep = blocks * state <= kMaxCachedValues;
  cache_valid_ = false;
  if (keep) cache_.resize(blocks * state);
  Eigen::VectorXd e(kB);
  double sse = 0.0;
  std::size_t block = 0;
  for (Eigen::Index first = 0; first < n; first += kB, ++block) {
    const int count = BlockCount(n, first);
    evaluator.Forward(x_, first, count);
    if (keep) evaluator.SaveState(cache_.data() + block * state);
    BlockResiduals(evaluator, y_, first, count, &e);
    sse += e.head(count).squaredNorm();
    if (sse / n_double > stop_above) return sse / n_double;
  }
  if (keep) {
    cache_valid_ = true;
    cached_shape_ = net.layer_sizes();
    cached_params_ = net.params();
  }
  return sse / n_double;
}

double CachedPasses::NormalEquations(const Network& net, Eigen::MatrixXd* jtj,
                                     Eigen::VectorXd* jte) {
  const bool hit =
      cache_valid_ && cached_shape_ == net.layer_sizes() && cached_params_ == net.params();
  if (!hit) return gyrocomp::NormalEquations(net, x_, y_, jtj, jte);
  const Eigen::Index n = x_.cols();
  BlockEvaluator evaluator(net);
  const std::size_t state = evaluator.state_size();
  NormalEquationsAccumulator acc(net, jtj, jte);
  std::size_t block = 0;
  for (Eigen::Index first = 0; first < n; first += kB, ++block) {
    evaluator.RestoreState(cache_.data() + block * state);
    acc.Add(&evaluator, y_, first, BlockCount(n, first));
  }
  return acc.Finish();
}

}  // namespace gyrocomp
