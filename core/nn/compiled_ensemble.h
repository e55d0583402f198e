#ifndef GYROCOMP_CORE_NN_COMPILED_ENSEMBLE_H_
#define GYROCOMP_CORE_NN_COMPILED_ENSEMBLE_H_

#include <memory>
#include <vector>

#include "core/nn/network.h"

namespace gyrocomp {

// The hot-path form of an anchored ensemble of single-hidden-layer networks
// ({3, H, 1} members, tanh hidden layer, linear output): what a compensator
// evaluates per sample instead of 2 x members Network::Forward() passes.
//
// Member k's anchored step for x = [u, du, d2u] is
//   s_k(x) = f_k(u, du, d2u) - f_k(u, 0, 0),
//   f_k(x) = c_k + sum_j v_kj tanh(b_kj + w0_kj u + w1_kj du + w2_kj d2u),
// and the mean step is (sum_k s_k) / K, members summed in order.
//
//  * The moving pass f_k(x) is evaluated exactly, with the operations of
//    Network::Forward in the same order (so it equals Forward() bit for
//    bit); every member's units run in one pass over a block of samples.
//  * The still pass F_k(u) = f_k(u, 0, 0) depends on u alone, so it is
//    tabulated per member at build time on u_i = kStillMinU + i h,
//    h = 1 / kStillCellsPerUnit, with F, h F' and h^2 F'' (exact
//    derivatives: tanh' = 1 - t^2, tanh'' = -2 t (1 - t^2)) and read back
//    by quintic Hermite interpolation; for u outside [kStillMinU,
//    kStillMaxU) it is evaluated exactly instead. That halves the tanh
//    evaluations per sample.
//
// Error (the stated bound, per member, normalised bias units): quintic
// Hermite interpolation of F on a cell of width h errs by at most
//   h^6 / 46080 * max |F^(6)|,   |F^(6)| <= sum_j |v_kj| |w0_kj|^6 * 52.27
// (52.27 = max |tanh^(6)|), plus the rounding of the interpolation, bounded
// by 64 * 2^-53 * (|c_k| + sum_j |v_kj|). step_error_bound() is the
// largest member's sum of the two; the mean step then differs from
// Model::PredictStep's by at most step_error_bound(), and a drift summed
// over N steps by at most N * span * step_error_bound() (tests/core/nn and
// tests/core/model check both on a trained default-recipe model: 1.1e-14
// per step there).
//
// Streaming vs batch: Step() performs, for its one sample, exactly the
// operations StepBlock() performs in each lane (the library is built with
// -ffp-contract=off; the lane loops may vectorise, with the same IEEE-754
// operations), so the two agree bit for bit for any split of a record.
//
// Thread safety: immutable after Create(); share as
// std::shared_ptr<const CompiledEnsemble>.
// Memory: (2 kStillCellsPerUnit (kStillMaxU - kStillMinU) + 1) x K x 3
// doubles for the table (148 KB for 12 members) plus the weights.
class CompiledEnsemble {
 public:
  static constexpr int kBlockSize = 64;
  static constexpr double kStillMinU = -0.5;
  static constexpr double kStillMaxU = 1.5;
  static constexpr int kStillCellsPerUnit = 256;

  // The compiled form of `members` (anchored), or null when it does not
  // apply: no members, or a member that is not {3, H, 1}.
  static std::unique_ptr<const CompiledEnsemble> Create(const std::vector<Network>& members);

  int num_members() const { return static_cast<int>(member_units_.size()) - 1; }
  // See the class comment; normalised bias units per member step.
  double step_error_bound() const { return step_error_bound_; }

  // One sample x = [u, du, d2u]: returns the mean step and, when
  // member_steps is not null, writes s_k to member_steps[k]. Does not
  // allocate.
  double Step(const double x[3], double* member_steps) const;

  // Columns [0, count) of x (3 x kBlockSize, column-major: x[3 j + f]):
  // the mean step of column j into step[j] and s_k into
  // member_steps[k * kBlockSize + j]. Lanes past count are computed on
  // neutral inputs and must be ignored. Does not allocate.
  // REQUIRES: 0 < count <= kBlockSize; member_steps has num_members() x
  // kBlockSize doubles.
  void StepBlock(const double* x, int count, double* step, double* member_steps) const;

  // The tabulated still pass of member k at u (exact outside the table), for
  // tests: what Step() subtracts.
  double Still(int k, double u) const;

 private:
  CompiledEnsemble() = default;

  // StepBlock's body, cloned for AVX-512 / AVX2 / baseline.
  void StepLanes(const double* x, int count, double* step, double* member_steps) const;

  // Units of all members, member after member (structure of arrays).
  std::vector<double> b_, w0_, w1_, w2_, v_;
  std::vector<int> member_units_;  // member k's units: [member_units_[k], member_units_[k + 1])
  std::vector<double> c_;          // output bias per member
  // Node i, member k: table_[(i * K + k) * 3 + {0, 1, 2}] = F, h F', h^2 F''.
  std::vector<double> table_;
  int num_cells_ = 0;
  double step_error_bound_ = 0.0;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_NN_COMPILED_ENSEMBLE_H_
