#ifndef GYROCOMP_CORE_TRAIN_OUTPUT_ERROR_START_H_
#define GYROCOMP_CORE_TRAIN_OUTPUT_ERROR_START_H_

#include <cstdint>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "core/nn/network.h"
#include "core/train/drift_refine.h"

namespace gyrocomp {

// A network trained for the drift objective of drift_refine.h from the
// start, instead of for the one-step targets.
//
// Why not MATLAB's U(-1, 1) start: the normalised features span four orders
// of magnitude. Ī is O(1); ΔĪ is ~1e-1 at a current step, ~1e-3 during the
// start-up transients and ~5e-5 (read noise) on a settled gyro. Hidden units
// with weights O(1) on ΔĪ are linear in it, so the network can only scale
// the rate, never tell a slow thermal drift from a fast discharge change,
// and the one-step objective (dominated by bias white noise) gives it no
// reason to grow those weights. So:
//
//  1. Hidden layer 1, unit h:  z_h = w0 Ī + w1 ΔĪ + w2 Δ²Ī + b,
//       w0 ~ U(-level_scale, level_scale),
//       w1 = ± 1 / (m1 σ1),  w2 = ± 1 / (m2 σ2),
//       log m ~ U(log rate_min, log rate_max),
//       b = -w0 c + U(-1/2, 1/2),  c ~ U(0, 1)
//     (each unit turns somewhere inside the training intensity range), where
//     σ1, σ2 are the robust noise levels (1.4826 MAD) of ΔĪ and Δ²Ī over the
//     training records: most steps of a bench record are settled, so the MAD
//     measures read noise. A unit with m = 3 is linear in the noise and
//     saturated by any real rate; one with m = 30000 is linear up to a
//     current step. Further hidden layers keep U(-1, 1). These weights stay
//     fixed.
//  2. The output layer (weights and bias) minimises the drift objective
//     exactly: the compensated residual is linear in it, so this is one
//     ridge-regularised least-squares solve,
//       min_θ Σ_r w_r || C (b̄_r - S_r θ) ||^2 + ridge * (tr N / K) ||θ||^2,
//       N = Σ_r w_r S_r' C S_r,
//     S_r(t, :) = Σ_{k=2..t} φ(x_k), φ = last hidden activations (minus
//     their still value φ(Ī, 0, 0) when anchored) and a 1 for the output
//     bias (not when anchored: it cancels), C centres each record. With hop
//     tracking, S_r also holds the record's mode basis (drift_refine.h),
//     solved with its own ridge, and each column of φ is summed from the
//     row its step is applied at.
//  3. Because the solve is closed-form, leaving one record out costs one
//     more K x K solve with that record's share of N removed. For every
//     record the drift predicted by the network solved without it is
//     returned: the held-out curves that model selection and the reported
//     held-out ratio use (records held out whole).
//
// Deterministic: same records, shape, options and seed give the same bits.
struct OutputErrorOptions {
  // Measured on simulated benches (docs/METHOD.md).
  double level_scale = 4.0;
  double rate_min = 3.0;
  double rate_max = 30000.0;
  // Multiplies every w2: 1 spreads the units over the scales of Δ²Ī as over
  // those of ΔĪ; 0 (measured best) leaves Δ²Ī out: at 1 s it is mostly read
  // noise, and the units that used it generalised worse.
  double second_difference_gain = 0.0;
  double ridge = 1e-7;  // relative to the mean diagonal of N
  bool anchored = false;
};

struct OutputErrorMember {
  Network network;
  // Per training record, in order: the centred normalised drift D̄ - mean
  // predicted by this member's hidden layer with the output layer solved on
  // the other records. Empty when there is only one record.
  std::vector<Eigen::VectorXd> held_out_drift;
  // Per training record, in order: the solution θ (output weights, the
  // output bias unless anchored, then the mode coefficients) of the solve
  // without that record, the one its held_out_drift curve comes from; with
  // SetOutputLayer it makes the network that record is scored on through
  // the live path. Empty when there is only one record.
  std::vector<Eigen::VectorXd> held_out_theta;
  // With hop tracking (DriftRecord::mode_basis), solved with the output
  // layer: per mode of HopModes::levels its [offset, slope] in normalised
  // bias units, the level offset + slope * u added to the drift while the
  // gyro is in that mode. Empty without.
  Eigen::VectorXd mode_coefficients;
};

// INVALID_ARGUMENT for an empty `train`, or a shape that is not {3,
// hidden..., 1} with at least one hidden layer; INTERNAL if the solve is not
// finite.
// Writes the network part of a solution θ (the layout above) into the
// output layer of `network` (its last hidden layer's size of weights, then
// the bias, 0 when anchored) and returns the mode coefficients, θ's tail.
Eigen::VectorXd SetOutputLayer(const Eigen::VectorXd& theta, bool anchored, Network& network);

absl::StatusOr<OutputErrorMember> StartOutputError(const std::vector<int>& layer_sizes,
                                                   const std::vector<DriftRecord>& train,
                                                   const OutputErrorOptions& options,
                                                   std::uint64_t seed);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_OUTPUT_ERROR_START_H_
