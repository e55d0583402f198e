#ifndef GYROCOMP_CORE_TRAIN_DRIFT_REFINE_H_
#define GYROCOMP_CORE_TRAIN_DRIFT_REFINE_H_

#include <functional>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "core/data/hop_modes.h"
#include "core/data/normaliser.h"
#include "core/data/record.h"
#include "core/nn/network.h"

namespace gyrocomp {

// Output-error ("simulation mode") refinement of a trained network.
//
// The one-step trainers minimise the error of each predicted bias step, but
// compensation integrates the steps: D̄_t = Σ_{k=2..t} ŷ_k, and a small mean
// step error grows linearly with record length (SEED-METHOD "integration is
// fragile"). This trainer minimises what compensation is judged by, the
// spread of the compensated bias of each record about its own mean:
//
//   e_t = ρ_t - mean_r(ρ),  ρ_t = b̄_t - D̄_t          (t = 0..n_r-1, per record r)
//   F(p) = Σ_r w_r Σ_t e_t^2 + weight_decay * Σ_j p_j^2,
//   w_r = 1 / (n_r * var_r^α),  var_r = (1/n_r) Σ_t (b̄_t - mean_r b̄)^2.
//
// The record weight sets what the fit trades against what. α = 1 makes F
// the sum of the records' squared compensated ratios: a short start-up
// record counts as much as an hour of current steps whose raw spread is ten
// times larger. α = 0 makes it the sum of their mean squared residuals in
// normalised units, so records with a large raw spread (current steps) weigh
// more and records whose drift is small and hard to explain (mode hops) less.
// Measured on simulated benches, α = 1/4 generalises best (docs/METHOD.md).
//
// by Levenberg-Marquardt. The Jacobian of e is the time-cumulated, per-record
// centred Jacobian of the network outputs:
//   ∂e_t/∂p = -(C_t - mean_r(C)),  C_t = Σ_{k=2..t} ∂ŷ_k/∂p,
// and each step solves (G'G + (weight_decay + μ) I) δ = -(G'e + weight_decay p).
//
// Early stopping: after every accepted step the held-out ratio (the RMS of
// the records' compensated ratios) is computed; the network with the
// lowest one is returned and training stops after max_fail epochs without a
// new best. Without held-out records the training ratio plays that role.
struct DriftRecord {
  Eigen::MatrixXd x;      // kNumFeatures x (n - 2): features of samples 2..n-1
  Eigen::MatrixXd still;  // x with the difference rows zeroed (anchoring)
  Eigen::VectorXd bias;   // n normalised bias values b̄_t
  double weight = 1.0;    // w_r above (1 / n_r for a constant record)
  // Hop tracking only (empty otherwise; core/data/hop_filter.h): x holds
  // the de-hopped features [u, Δu, Δ²u], column k is applied to the drift at
  // row applied_row[k] (a candidate one row late; bias.size() = never), and
  // row t of mode_basis holds, for each mode m of HopModes::levels, the
  // pair [1{mode m}, 1{mode m} u] of the last sample applied by row t.
  std::vector<Eigen::Index> applied_row;
  Eigen::MatrixXd mode_basis;  // n x 2 * levels, or 0 x 0
};

// Builds the normalised per-record data with weights for `spread_exponent`
// α (above, >= 0). Records shorter than 3 samples are skipped. With
// enabled `hops`, the hop-tracking fields above are filled.
std::vector<DriftRecord> MakeDriftRecords(const std::vector<Record>& records,
                                          const Normaliser& normaliser,
                                          double spread_exponent = 1.0,
                                          const HopModes* hops = nullptr);

struct DriftRefineOptions {
  int epochs = 100;  // LM steps at most
  double mu = 1e-3;  // initial damping (MATLAB trainlm's)
  double mu_dec = 0.1;
  double mu_inc = 10.0;
  double mu_max = 1e10;       // stop when no damping lowers F
  double weight_decay = 0.0;  // on Σ p_j^2 (normalised units)
  int max_fail = 6;           // epochs without a better held-out ratio
  // Train the anchored step f(x) - f(Ī, 0, 0) (core/model/model.h).
  bool anchored = false;
};

struct DriftRefineResult {
  Network network;
  int epochs = 0;
  double train_ratio = 0.0;     // of the returned network
  double held_out_ratio = 0.0;  // of the returned network (train ratio if none)
};

// (epoch, training ratio, held-out ratio)
using DriftEpochFn = std::function<void(int, double, double)>;

// INVALID_ARGUMENT when `train` is empty or a record's shapes disagree;
// CANCELLED when cancelled() turns true. Deterministic.
absl::StatusOr<DriftRefineResult> RefineOnDrift(const Network& initial,
                                                const std::vector<DriftRecord>& train,
                                                const std::vector<DriftRecord>& held_out,
                                                const DriftRefineOptions& options,
                                                const DriftEpochFn& on_epoch = {},
                                                const std::function<bool()>& cancelled = {});

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_DRIFT_REFINE_H_
