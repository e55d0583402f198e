#include "core/train/drift_refine.h"

#include <cmath>
#include <utility>

#include "Eigen/Cholesky"
#include "core/data/features.h"
#include "core/nn/derivatives.h"

namespace gyrocomp {
namespace {

// Centred compensated residual of one record for the current network:
// ρ_t = b̄_t - D̄_t, returned minus its mean.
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

double CentredEnergy(const Eigen::VectorXd& v) { return (v.array() - v.mean()).square().sum(); }

// Σ_r w_r Σ e^2 over records and Σ_r w_r Σ (b̄ - mean)^2: their quotient is
// the weighted mean of the records' squared compensated ratios, with weights
// w_r Σ (b̄ - mean)^2 = var_r^(1-α) (all equal for α = 1).
struct Spread {
  double residual = 0.0;
  double raw = 0.0;
  double Ratio() const { return raw > 0 ? std::sqrt(residual / raw) : 1.0; }
};

Spread Evaluate(const Network& net, const std::vector<DriftRecord>& records, bool anchored) {
  Spread s;
  for (const DriftRecord& r : records) {
    s.residual += r.weight * CentredResidual(net, r, anchored).squaredNorm();
    s.raw += r.weight * CentredEnergy(r.bias);
  }
  return s;
}

// Accumulates G'G and G'e over records, G = centred cumulative Jacobian.
void NormalSystem(const Network& net, const std::vector<DriftRecord>& records, bool anchored,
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

}  // namespace

std::vector<DriftRecord> MakeDriftRecords(const std::vector<Record>& records,
                                          const Normaliser& normaliser, double spread_exponent) {
  std::vector<DriftRecord> out;
  for (const Record& rec : records) {
    if (rec.size() <= static_cast<std::size_t>(kFirstFeatureSample)) continue;
    const FeatureSet f = MakeFeatures({rec}, normaliser);
    DriftRecord d;
    d.x = Eigen::Map<const Eigen::MatrixXd>(f.x.data(), kNumFeatures, f.num_samples());
    d.still = Eigen::MatrixXd::Zero(kNumFeatures, f.num_samples());
    d.still.row(0) = d.x.row(0);
    d.bias.resize(static_cast<Eigen::Index>(rec.size()));
    for (std::size_t t = 0; t < rec.size(); ++t) {
      d.bias[static_cast<Eigen::Index>(t)] = normaliser.NormaliseBias(rec.bias_hz[t]);
    }
    const double n = static_cast<double>(d.bias.size());
    const double variance = CentredEnergy(d.bias) / n;
    d.weight = (variance > 0.0 ? std::pow(variance, -spread_exponent) : 1.0) / n;
    out.push_back(std::move(d));
  }
  return out;
}

absl::StatusOr<DriftRefineResult> RefineOnDrift(const Network& initial,
                                                const std::vector<DriftRecord>& train,
                                                const std::vector<DriftRecord>& held_out,
                                                const DriftRefineOptions& o,
                                                const DriftEpochFn& on_epoch,
                                                const std::function<bool()>& cancelled) {
  if (train.empty()) return absl::InvalidArgumentError("drift refinement needs records");
  for (const auto* set : {&train, &held_out}) {
    for (const DriftRecord& r : *set) {
      if (r.x.rows() != initial.num_inputs() ||
          r.x.cols() != std::max<Eigen::Index>(0, r.bias.size() - kFirstFeatureSample)) {
        return absl::InvalidArgumentError("drift refinement: record shapes disagree");
      }
    }
  }
  const std::vector<DriftRecord>& selection = held_out.empty() ? train : held_out;
  Network net = initial;
  auto objective = [&](const Network& n, double* ratio) {
    const Spread s = Evaluate(n, train, o.anchored);
    *ratio = s.Ratio();
    return s.residual + o.weight_decay * n.params().squaredNorm();
  };
  double train_ratio = 0.0;
  double f = objective(net, &train_ratio);
  DriftRefineResult best{net, 0, train_ratio, Evaluate(net, selection, o.anchored).Ratio()};
  if (on_epoch) on_epoch(0, train_ratio, best.held_out_ratio);

  double mu = o.mu;
  int fails = 0;
  Eigen::MatrixXd gtg;
  Eigen::VectorXd gte;
  for (int epoch = 1; epoch <= o.epochs; ++epoch) {
    if (cancelled && cancelled()) return absl::CancelledError("training cancelled");
    NormalSystem(net, train, o.anchored, &gtg, &gte);
    // e(p + δ) ≈ e + G δ  =>  (G'G + (λ + μ) I) δ = -(G'e + λ p).
    const Eigen::VectorXd rhs = -(gte + o.weight_decay * net.params());
    bool accepted = false;
    while (mu <= o.mu_max) {
      Eigen::MatrixXd a = gtg;
      a.diagonal().array() += o.weight_decay + mu;
      const Eigen::VectorXd delta = a.ldlt().solve(rhs);
      Network trial = net;
      trial.set_params(net.params() + delta);
      double trial_ratio = 0.0;
      const double trial_f = objective(trial, &trial_ratio);
      if (std::isfinite(trial_f) && trial_f < f) {
        net = std::move(trial);
        f = trial_f;
        train_ratio = trial_ratio;
        mu *= o.mu_dec;
        accepted = true;
        break;
      }
      mu *= o.mu_inc;
    }
    if (!accepted) break;  // no damping lowers F: converged
    const double held = Evaluate(net, selection, o.anchored).Ratio();
    if (on_epoch) on_epoch(epoch, train_ratio, held);
    if (held < best.held_out_ratio) {
      best = {net, epoch, train_ratio, held};
      fails = 0;
    } else if (++fails >= o.max_fail) {
      break;
    }
  }
  return best;
}

}  // namespace gyrocomp
