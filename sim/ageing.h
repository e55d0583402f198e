#ifndef GYROCOMP_SIM_AGEING_H_
#define GYROCOMP_SIM_AGEING_H_

#include "sim/gyro_params.h"

namespace gyrocomp::sim {

// How a gyro has changed since its model was trained (docs/SIMULATOR.md
// "Ageing"): the drift alarms' test case.
struct Ageing {
  // Relative change of every coupling of the bias to the intensity: the Lamb
  // coefficients k1, k2 and k_m and the mode offsets c_m (which follow the
  // Lamb curve) are multiplied by 1 + coupling_change. 0.3: the gyro now
  // drifts 30 % more per unit intensity change than when it was trained.
  double coupling_change = 0.0;
  // Relative drift of the intensity monitor's gain per hour of record time:
  // the measured intensity is the true one times 1 + rate * t_h, t_h the
  // hours since the record's first sample (a drifting photodiode or its
  // amplifier; the light itself does not change).
  double monitor_gain_drift_per_h = 0.0;
};

// `params` aged by `ageing`; the serial is kept (the same gyro, older).
GyroParams Aged(const GyroParams& params, const Ageing& ageing);

}  // namespace gyrocomp::sim

#endif  // GYROCOMP_SIM_AGEING_H_
