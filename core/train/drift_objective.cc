#include "core/train/drift_objective.h"

#include "core/data/features.h"
#include "core/nn/derivatives.h"
#include "core/train/drift_refine.h"

namespace gyrocomp {

double CentredEnergy(const Eigen::VectorXd& v) { return (v.array() - v.mean()).square().sum(); }

Eigen::VectorXd CentredResidual(const Network& net, const DriftRecord& r, bool anchored) {
  const Eigen::Index n = r.bias.size();
  Eigen::VectorXd rho = r.bias;
  if (n > kFirstFeatureSample) {
    Eigen::VectorXd steps = net.ForwardBatch(r.x);
    if (anchored) steps -= net.ForwardBatch(r.still);
    double drift = 0.0;
    for (Eigen::Index t = kFirstFeatureSample; t < n; ++t) {
      drift += steps[t - kFirstFeatureSample];
      rho[t] -= drift;
    }
  }
  return rho.array() - rho.mean();
}

DriftSpread EvaluateDrift(const Network& net, const std::vector<DriftRecord>& records,
                          bool anchored) {
  DriftSpread s;
  for (const DriftRecord& r : records) {
    s.residual += r.weight * CentredResidual(net, r, anchored).squaredNorm();
    s.raw += r.weight * CentredEnergy(r.bias);
  }
  return s;
}

void DriftNormalSystem(const Network& net, const std::vector<DriftRecord>& records, bool anchored,
                       Eigen::MatrixXd* gtg, Eigen::VectorXd* gte) {
  const int p = net.num_params();
  gtg->setZero(p, p);
  gte->setZero(p);
  for (const DriftRecord& r : records) {
    const Eigen::Index n = r.bias.size();
    if (n <= kFirstFeatureSample) continue;
    Eigen::MatrixXd j = ResidualJacobian(net, r.x);  // (n-2) x P
    if (anchored) j -= ResidualJacobian(net, r.still);
    Eigen::MatrixXd g = Eigen::MatrixXd::Zero(n, p);
    Eigen::RowVectorXd acc = Eigen::RowVectorXd::Zero(p);
    for (Eigen::Index t = kFirstFeatureSample; t < n; ++t) {
      acc += j.row(t - kFirstFeatureSample);
      g.row(t) = -acc;  // ∂ρ_t/∂p
    }
    g.rowwise() -= g.colwise().mean();
    const Eigen::VectorXd e = CentredResidual(net, r, anchored);
    gtg->selfadjointView<Eigen::Lower>().rankUpdate(g.transpose(), r.weight);
    *gte += r.weight * (g.transpose() * e);
  }
  *gtg = gtg->selfadjointView<Eigen::Lower>();
}

}  // namespace gyrocomp
