#ifndef GYROCOMP_SIM_KNOWN_LAW_H_
#define GYROCOMP_SIM_KNOWN_LAW_H_

#include <vector>

#include "sim/gyro_params.h"
#include "sim/simulator.h"

namespace gyrocomp::sim {

// The simulator's own drift law (GyroPhysics::DriftLaw) at every sample of a
// simulated record, evaluated at the intensity `intensity_v` (volts, e.g. a
// smoothed monitor reading) instead of the true one:
//   law[n] = DriftLaw(intensity_v[n] / I0 - 1, block_c[n], r[n], mode[n],
//                     hop_scale[n])
// with the record's true mode, visit, block temperature and heating rate.
// With truth.intensity_true_v it returns truth.drift_hz (up to rounding),
// except on a hop's first sample, which mixes two modes (the law here uses
// the new one). This is what a model that knew the law exactly would
// predict from that intensity: the known-law bound of the reproduction.
// REQUIRES: intensity_v.size() == truth.drift_hz.size(), and `params` are
// the ones the record was simulated with.
std::vector<double> KnownLawDrift(const GyroParams& params, const GroundTruth& truth,
                                  const std::vector<double>& intensity_v);

}  // namespace gyrocomp::sim

#endif  // GYROCOMP_SIM_KNOWN_LAW_H_
