#include "sim/ageing.h"

namespace gyrocomp::sim {

GyroParams Aged(const GyroParams& params, const Ageing& ageing) {
  GyroParams aged = params;
  const double factor = 1.0 + ageing.coupling_change;
  aged.lamb_hz *= factor;
  aged.lamb2_hz *= factor;
  for (LongitudinalMode& mode : aged.modes) {
    mode.lamb_hz *= factor;
    mode.bias_offset_hz *= factor;
    mode.own_offset_hz *= factor;
    mode.extra_curvature_hz *= factor;
  }
  aged.monitor_gain_drift_per_h += ageing.monitor_gain_drift_per_h;
  return aged;
}

}  // namespace gyrocomp::sim
