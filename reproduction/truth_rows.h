#ifndef GYROCOMP_REPRODUCTION_TRUTH_ROWS_H_
#define GYROCOMP_REPRODUCTION_TRUTH_ROWS_H_

#include <vector>

#include "absl/status/statusor.h"
#include "reproduction/experiments.h"
#include "reproduction/reproduction.h"

namespace gyrocomp {

// The two rows of an experiment that use the simulator's ground truth,
// scored on the same raw test records as every recipe (the causal bias
// deglitch of core/live/live_score.h, then ScoreCompensation):
//
//   oracle  raw bias minus the true drift: the floor left by what no
//           intensity model can explain (random walk, flicker, white noise).
//   bound   raw bias minus the simulator's own drift law (sim/known_law.h)
//           evaluated at the measured intensity after the best causal
//           smoothing: the live intensity guard (SpikeGuard with
//           LiveOptions' defaults: glitches and stuck runs bridged), then an
//           exponential average of the de-hopped intensity u = x - δ (the
//           true mode's offset taken off, so a hop is not smeared),
//             ū_n = ū_{n-1} + (1 - e^{-Δt_n/τ}) (u_n - ū_{n-1}),
//           with τ from kBoundSmoothingS chosen to minimise the pooled ratio
//           over all serials' test records of the experiment (smoothing_s
//           says which). The law is given the true mode, visit, block
//           temperature and heating rate: the bound is what a model with
//           perfect knowledge of the structure reaches from the monitor's
//           reading, so what it loses against the oracle is the monitor's
//           fault (gain drift, temperature coefficient, read noise, faults).
struct TruthRows {
  ReproductionRow oracle;
  ReproductionRow bound;
};
absl::StatusOr<TruthRows> ComputeTruthRows(const ReproductionOptions& options,
                                           const Experiment& experiment);

// The smoothing time constants the bound chooses from, seconds (0: none).
inline constexpr double kBoundSmoothingS[] = {0.0, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0};

}  // namespace gyrocomp

#endif  // GYROCOMP_REPRODUCTION_TRUTH_ROWS_H_
