#include "sim/gyro_params.h"

#include "sim/rng.h"

namespace gyrocomp::sim {
namespace {

// Separates the parameter stream from the noise streams of the same serial.
constexpr std::uint64_t kParamsDomain = 0x6779726f70617261ULL;

}  // namespace

GyroParams ParamsForSerial(std::string_view serial) {
  Rng rng(Mix64(Fnv1a64(serial) ^ kParamsDomain));
  GyroParams p;
  p.serial = std::string(serial);

  // The draw order below is part of the contract: changing it changes every
  // simulated gyro. Append new draws at the end.
  p.intensity_nominal_v = rng.Uniform(2.0, 3.0);
  p.intensity_read_noise_v = p.intensity_nominal_v * rng.Uniform(1e-6, 2e-6);

  p.lamb_hz = 20.0 * rng.Uniform(0.75, 1.25);
  p.lamb2_hz = rng.Sign() * p.lamb_hz * rng.Uniform(15.0, 25.0);

  p.ignition_gain_rel = rng.Uniform(0.008, 0.014);
  p.ignition_tau_s = rng.Uniform(25.0, 50.0);

  p.current_nominal_ma = rng.Uniform(1.2, 1.8);
  p.discharge_voltage_v = rng.Uniform(700.0, 1000.0);
  p.current_lag_s = rng.Uniform(4.0, 12.0);
  p.intensity_per_ma = rng.Uniform(0.09, 0.13);
  p.intensity_per_ma2 = rng.Uniform(-0.15, -0.05);

  p.block_rise_k = rng.Uniform(8.0, 14.0);
  p.bore_gradient_k = rng.Uniform(1.5, 3.0);
  p.block_tau_s = rng.Uniform(120.0, 200.0);
  p.bore_heat_fraction = rng.Uniform(0.05, 0.15);
  p.mount_tau_s = rng.Uniform(200.0, 400.0);
  p.intensity_per_k = -rng.Uniform(0.012, 0.018) / p.block_rise_k;
  p.intensity_per_k2 = rng.Uniform(-3e-5, 3e-5);

  const double lamb_sign = p.lamb_hz >= 0.0 ? 1.0 : -1.0;
  p.bias_per_k_hz = -lamb_sign * rng.Uniform(0.012, 0.02);
  p.stress_hz_per_k_min = lamb_sign * rng.Uniform(0.002, 0.005);
  p.stress2_hz_per_k_min2 = lamb_sign * rng.Uniform(2e-3, 4e-3);
  p.null_bias_hz = rng.Uniform(-0.5, 0.5);

  // Neighbour modes sit clearly above and below mode 0 in intensity (so the
  // level identifies the mode), with their own bias offset and coupling.
  p.modes[0] = {0.0, 0.0, p.lamb_hz};
  const double flip = rng.Sign();  // which neighbour has the flipped slope
  p.modes[1].intensity_offset_rel = -rng.Uniform(0.06, 0.09);
  p.modes[1].bias_offset_hz = rng.Sign() * rng.Uniform(0.05, 0.1);
  p.modes[1].lamb_hz = flip * p.lamb_hz * rng.Uniform(0.6, 1.2);
  p.modes[2].intensity_offset_rel = rng.Uniform(0.06, 0.09);
  p.modes[2].bias_offset_hz = rng.Sign() * rng.Uniform(0.05, 0.1);
  p.modes[2].lamb_hz = -flip * p.lamb_hz * rng.Uniform(0.6, 1.2);

  p.white_noise_hz = rng.Uniform(0.0045, 0.0065);
  p.random_walk_hz_per_sqrt_s = rng.Uniform(0.6e-4, 1.0e-4);
  return p;
}

}  // namespace gyrocomp::sim
