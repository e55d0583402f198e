#include "sim/known_law.h"

#include "sim/gyro_physics.h"

namespace gyrocomp::sim {

std::vector<double> KnownLawDrift(const GyroParams& params, const GroundTruth& truth,
                                  const std::vector<double>& intensity_v) {
  const GyroPhysics physics(params);
  std::vector<double> law(intensity_v.size());
  for (std::size_t n = 0; n < law.size(); ++n) {
    PhysicsInputs in;
    in.mode = truth.mode[n];
    in.hop_scale = truth.hop_scale[n];
    law[n] = physics.DriftLaw(intensity_v[n] / params.intensity_nominal_v - 1.0,
                              truth.block_temperature_c[n], truth.block_rate_k_per_min[n], in);
  }
  return law;
}

}  // namespace gyrocomp::sim
