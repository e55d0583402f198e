#include "sim/gyro_params.h"

#include "sim/rng.h"

namespace gyrocomp::sim {
namespace {

// Separates the parameter stream from the noise streams of the same serial.
constexpr std::uint64_t kParamsDomain = 0x6779726f70617261ULL;
// The hard-only fields' stream, apart from the easy one so that adding them
// changes no easy draw.
constexpr std::uint64_t kHardParamsDomain = 0x68617264706172ULL;

void DrawHardFields(std::string_view serial, GyroParams& p) {
  Rng rng(Mix64(Fnv1a64(serial) ^ kHardParamsDomain));
  p.monitor_tempco_per_k = rng.Sign() * rng.Uniform(50e-6, 300e-6);
  p.flicker_pole_std_hz = rng.Uniform(0.004, 0.006);
  p.hop_size_spread = 0.3;
  // A neighbour mode sits off the gain centre, where the Lamb curve bends
  // differently: its own curvature, of either sign, up to a few times k2.
  for (int m = 1; m < kNumModes; ++m) {
    p.modes[m].extra_curvature_hz = rng.Sign() * p.lamb_hz * rng.Uniform(50.0, 150.0);
  }
}

}  // namespace

GyroParams ParamsForSerial(std::string_view serial, SimProfile profile) {
  Rng rng(Mix64(Fnv1a64(serial) ^ kParamsDomain));
  GyroParams p;
  p.serial = std::string(serial);

  // The draw order below is part of the contract: changing it changes every
  // simulated gyro. Append new draws at the end.
  p.intensity_nominal_v = rng.Uniform(2.0, 3.0);
  p.intensity_read_noise_v = p.intensity_nominal_v * rng.Uniform(1e-6, 2e-6);

  p.lamb_hz = 20.0 * rng.Uniform(0.75, 1.25);
  p.lamb2_hz = rng.Sign() * p.lamb_hz * rng.Uniform(15.0, 25.0);

  p.ignition_gain_rel = rng.Uniform(0.005, 0.009);
  p.ignition_tau_s = rng.Uniform(25.0, 50.0);

  p.current_nominal_ma = rng.Uniform(1.2, 1.8);
  p.discharge_voltage_v = rng.Uniform(700.0, 1000.0);
  p.current_lag_s = rng.Uniform(4.0, 12.0);
  p.intensity_per_ma = rng.Uniform(0.09, 0.13);
  p.intensity_per_ma2 = rng.Uniform(-0.15, -0.05);

  p.block_rise_k = rng.Uniform(10.0, 13.0);
  p.bore_gradient_k = rng.Uniform(1.5, 3.0);
  p.block_tau_s = rng.Uniform(120.0, 200.0);
  p.bore_heat_fraction = rng.Uniform(0.05, 0.15);
  p.mount_tau_s = rng.Uniform(200.0, 400.0);
  p.intensity_per_k = -rng.Uniform(0.018, 0.024) / p.block_rise_k;
  p.intensity_per_k2 = rng.Uniform(-5e-6, 5e-6);

  // Signs fixed against k1 > 0 (see the header).
  p.bias_per_k_hz = -rng.Uniform(0.002, 0.005);
  p.stress_hz_per_k_min = rng.Uniform(0.002, 0.005);
  p.stress2_hz_per_k_min2 = rng.Uniform(0.002, 0.004);
  p.null_bias_hz = rng.Uniform(-0.5, 0.5);

  // A hop lands on a neighbouring longitudinal mode whose losses differ a
  // little: the intensity steps by δ_m and the bias steps as the Lamb curve
  // predicts for that intensity change, F(δ) = k1 δ + k2 δ², plus a small
  // mode-specific part ε_m. Within the new mode the bias/intensity trend has
  // its own slope k_m; one neighbour's has the opposite sign.
  p.modes[0] = {0.0, 0.0, p.lamb_hz};
  const double flip = rng.Sign();  // which neighbour has the flipped slope
  for (int m = 1; m < kNumModes; ++m) {
    LongitudinalMode& mode = p.modes[m];
    const double side = m == 1 ? -1.0 : 1.0;
    const double d = side * rng.Uniform(0.003, 0.004);
    mode.intensity_offset_rel = d;
    mode.own_offset_hz = rng.Uniform(-0.02, 0.02);
    mode.bias_offset_hz = p.lamb_hz * d + p.lamb2_hz * d * d + mode.own_offset_hz;
    mode.lamb_hz = (m == 1 ? flip : -flip) * p.lamb_hz * rng.Uniform(0.8, 1.5);
  }

  p.white_noise_hz = rng.Uniform(0.0045, 0.0065);
  p.random_walk_hz_per_sqrt_s = rng.Uniform(0.6e-4, 1.0e-4);
  if (profile == SimProfile::kHard) DrawHardFields(serial, p);
  return p;
}

}  // namespace gyrocomp::sim
