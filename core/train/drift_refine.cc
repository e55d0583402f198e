#include "core/train/drift_refine.h"

#include <cmath>
#include <utility>

#include "Eigen/Cholesky"
#include "core/data/features.h"
#include "core/nn/derivatives.h"
#include "core/train/drift_objective.h"

namespace gyrocomp {

namespace {

// The de-hopped features and where each step lands (DriftRecord).
void FillHopFeatures(const Record& rec, const Normaliser& normaliser, const HopModes& hops,
                     DriftRecord& d) {
  const Eigen::Index n = static_cast<Eigen::Index>(rec.size());
  const int modes = static_cast<int>(hops.levels.size());
  d.x = Eigen::MatrixXd::Zero(kNumFeatures, n - kFirstFeatureSample);
  d.applied_row.assign(static_cast<std::size_t>(n - kFirstFeatureSample), n);
  d.mode_basis = Eigen::MatrixXd::Zero(n, 2 * modes);
  HopFilter filter(hops.rule);
  HopSample out[2];
  Eigen::RowVectorXd last = Eigen::RowVectorXd::Zero(2 * modes);
  for (Eigen::Index t = 0; t < n; ++t) {
    const int count = filter.Push(
        normaliser.NormaliseIntensity(rec.intensity_v[static_cast<std::size_t>(t)]), out);
    for (int j = 0; j < count; ++j) {
      const Eigen::Index k = out[j].index - kFirstFeatureSample;
      d.x.col(k) << out[j].u, out[j].du, out[j].d2u;
      d.applied_row[static_cast<std::size_t>(k)] = t;
      last.setZero();
      const int m = hops.ModeOf(out[j].h);
      if (m >= 0) {
        last[2 * m] = 1.0;
        last[2 * m + 1] = out[j].u;
      }
    }
    d.mode_basis.row(t) = last;
  }
}

}  // namespace

std::vector<DriftRecord> MakeDriftRecords(const std::vector<Record>& records,
                                          const Normaliser& normaliser, double spread_exponent,
                                          const HopModes* hops) {
  std::vector<DriftRecord> out;
  for (const Record& rec : records) {
    if (rec.size() <= static_cast<std::size_t>(kFirstFeatureSample)) continue;
    DriftRecord d;
    if (hops != nullptr && hops->enabled()) {
      FillHopFeatures(rec, normaliser, *hops, d);
    } else {
      const FeatureSet f = MakeFeatures({rec}, normaliser);
      d.x = Eigen::Map<const Eigen::MatrixXd>(f.x.data(), kNumFeatures, f.num_samples());
    }
    d.still = Eigen::MatrixXd::Zero(kNumFeatures, d.x.cols());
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
    const DriftSpread s = EvaluateDrift(n, train, o.anchored);
    *ratio = s.Ratio();
    return s.residual + o.weight_decay * n.params().squaredNorm();
  };
  double train_ratio = 0.0;
  double f = objective(net, &train_ratio);
  DriftRefineResult best{net, 0, train_ratio, EvaluateDrift(net, selection, o.anchored).Ratio()};
  if (on_epoch) on_epoch(0, train_ratio, best.held_out_ratio);

  double mu = o.mu;
  int fails = 0;
  Eigen::MatrixXd gtg;
  Eigen::VectorXd gte;
  for (int epoch = 1; epoch <= o.epochs; ++epoch) {
    if (cancelled && cancelled()) return absl::CancelledError("training cancelled");
    DriftNormalSystem(net, train, o.anchored, &gtg, &gte);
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
    const double held = EvaluateDrift(net, selection, o.anchored).Ratio();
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
