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
void BlockResiduals(const BlockEvaluator& evaluator, const Eigen::VectorXd& y,
                    Eigen::Index first, int count, Eigen::VectorXd* e) {
  const double* out = evaluator.outputs();
  for (int s = 0; s < count; ++s) (*e)[s] = out[s] - y[first + s];
}

}  // namespace

double MeanSquaredError(const Network& net, const Eigen::MatrixXd& x,
                        const Eigen::VectorXd& y) {
  assert(y.size() == x.cols() && x.cols() > 0);
  const Eigen::Index n = x.cols();
  BlockEvaluator evaluator(net);
  Eigen::VectorXd e(kB);
  double sse = 0.0;
  for (Eigen::Index first = 0; first < n; first += kB) {
    const int count = BlockCount(n, first);
    evaluator.Forward(x, first, count);
    BlockResiduals(evaluator, y, first, count, &e);
    sse += e.head(count).squaredNorm();
  }
  return sse / static_cast<double>(n);
}

double MeanSquaredErrorGradient(const Network& net, const Eigen::MatrixXd& x,
                                const Eigen::VectorXd& y,
                                Eigen::VectorXd* gradient) {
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

double NormalEquations(const Network& net, const Eigen::MatrixXd& x,
                       const Eigen::VectorXd& y, Eigen::MatrixXd* jtj,
                       Eigen::VectorXd* jte) {
  assert(y.size() == x.cols() && x.cols() > 0);
  const Eigen::Index n = x.cols();
  const int p = net.num_params();
  BlockEvaluator evaluator(net);
  Eigen::MatrixXd jac(kB, p);
  Eigen::VectorXd e(kB);
  jtj->setZero(p, p);
  jte->setZero(p);
  double sse = 0.0;
  for (Eigen::Index first = 0; first < n; first += kB) {
    const int count = BlockCount(n, first);
    evaluator.Forward(x, first, count);
    BlockResiduals(evaluator, y, first, count, &e);
    evaluator.OutputJacobian(&jac);
    sse += e.head(count).squaredNorm();
    jte->noalias() += jac.topRows(count).transpose() * e.head(count);
    // J'J += Jb' Jb over all kB rows (lower triangle; mirrored below). Stale
    // lanes of a short last block are zeroed so they add exactly nothing.
    if (count < kB) jac.bottomRows(kB - count).setZero();
    AddLowerGram(jac.data(), kB, p, jtj->data());
  }
  jtj->triangularView<Eigen::StrictlyUpper>() = jtj->transpose();
  return sse;
}

}  // namespace gyrocomp
