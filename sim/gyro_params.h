#ifndef GYROCOMP_SIM_GYRO_PARAMS_H_
#define GYROCOMP_SIM_GYRO_PARAMS_H_

#include <array>
#include <string>
#include <string_view>

#include "sim/profile.h"

namespace gyrocomp::sim {

// One longitudinal mode the path-length control can lock to. Mode 0 is the
// one the gyro starts in; modes 1 and 2 are the neighbours a hop lands on.
struct LongitudinalMode {
  double intensity_offset_rel = 0.0;  // δ_m: intensity offset, I0 units
  double bias_offset_hz = 0.0;        // c_m: bias offset against mode 0, Hz
  double lamb_hz = 0.0;               // k_m: bias per unit relative intensity
  // ε_m, the mode-specific part of c_m (c_m = k1 δ_m + k2 δ_m² + ε_m); only
  // the hard profile's hop-size variation reads it.
  double own_offset_hz = 0.0;
  // Hard profile: curvature of this mode's own coupling, added to k2 (the
  // drift has (k2 + κ_m) u² in mode m). 0 in the easy profile.
  double extra_curvature_hz = 0.0;
};

inline constexpr int kNumModes = 3;

// The physical constants of one simulated four-frequency gyro. Every value is
// drawn deterministically from the serial number by ParamsForSerial(); the
// ranges in brackets are the draw ranges (docs/SIMULATOR.md says why).
//
// Model summary (x = I/I0 - 1 is relative intensity, ΔT = block temperature
// minus its warm reference, r = dT_block/dt in K/min, u = x - δ_m):
//   x     = δ_m - g e^{-t/τ_g} + a_i Δi + a_i2 Δi² + a_T ΔT + a_T2 ΔT²
//   drift = b0 + c_m + k_m u + k2 u² + β_T ΔT + s1 r + s2 r²
// where Δi is the lagged discharge current minus nominal and t is time since
// ignition. The thermal state comes from a bore -> block -> mount network.
struct GyroParams {
  std::string serial;

  // Light-intensity monitor.
  double intensity_nominal_v = 0.0;     // I0 [2.0, 3.0] V, warm, mode 0
  double intensity_read_noise_v = 0.0;  // per 1 s sample, [1, 2] ppm of I0
  // Relative drift of the monitor's gain per hour of record time (measured
  // intensity = true x (1 + rate x t_h)); 0 for every drawn gyro, set by
  // Aged() (sim/ageing.h).
  double monitor_gain_drift_per_h = 0.0;

  // Lamb-coefficient coupling of bias to intensity (mode 0).
  double lamb_hz = 0.0;   // k1 = k_0: 20 Hz x [0.75, 1.25]
  double lamb2_hz = 0.0;  // k2: ±k1 x [15, 25] (curvature of the coupling)

  // Ignition transient of the discharge gain (intensity rises to steady).
  double ignition_gain_rel = 0.0;  // g [0.005, 0.009]
  double ignition_tau_s = 0.0;     // τ_g [25, 50] s

  // Discharge. Intensity follows the current through a first-order lag.
  double current_nominal_ma = 0.0;   // total of both arms [1.2, 1.8] mA
  double discharge_voltage_v = 0.0;  // [700, 1000] V; heat = V * current
  double current_lag_s = 0.0;        // τ_i [4, 12] s
  double intensity_per_ma = 0.0;     // a_i [0.09, 0.13] per mA
  double intensity_per_ma2 = 0.0;    // a_i2 [-0.15, -0.05] per mA² (saturation)

  // Thermal network: discharge heat -> bore -> block -> mount <- ambient.
  double block_rise_k = 0.0;        // warm block minus mount at nominal [10, 13] K
  double bore_gradient_k = 0.0;     // warm bore minus block at nominal [1.5, 3] K
  double block_tau_s = 0.0;         // [120, 200] s (about 10 min settling)
  double bore_heat_fraction = 0.0;  // C_b / (C_b + C_k) [0.05, 0.15]
  double mount_tau_s = 0.0;         // ambient -> mount lag [200, 400] s
  // a_T = -w / block_rise_k, w [0.018, 0.024] the warm-up intensity fall
  // from cold to warm (diffraction loss as the cavity deforms).
  double intensity_per_k = 0.0;
  double intensity_per_k2 = 0.0;  // a_T2 [-5e-6, 5e-6] per K²

  // Thermal bias terms. Their signs are fixed against k1 (> 0) so that
  // during warm-up (ΔT < 0, r > 0, x > 0) they reinforce the intensity-driven
  // drift instead of cancelling it: a gyro whose terms cancelled would show
  // no start-up drift, unlike the paper's.
  double bias_per_k_hz = 0.0;          // β_T -[0.002, 0.005] Hz/K
  double stress_hz_per_k_min = 0.0;    // s1 [0.002, 0.005] Hz per (K/min)
  double stress2_hz_per_k_min2 = 0.0;  // s2 [0.002, 0.004] Hz per (K/min)²
  double null_bias_hz = 0.0;           // b0 [-0.5, 0.5] Hz

  // Longitudinal modes. modes[0]: δ = 0, c = 0, k = k1. Neighbours:
  // δ_1 -[0.003, 0.004], δ_2 +[0.003, 0.004]; the bias step at a hop follows
  // the Lamb curve, c_m = k1 δ_m + k2 δ_m² + ε_m, ε_m [-0.02, 0.02] Hz (so a
  // hop and a fast current step of the same size look alike);
  // |k_m| = k1 x [0.8, 1.5] with exactly one neighbour coupling with the
  // opposite sign to mode 0 (the trend flip after a hop).
  std::array<LongitudinalMode, kNumModes> modes{};

  // Noise the intensity does not explain.
  double white_noise_hz = 0.0;             // per 1 s sample [0.0045, 0.0065] Hz
  double random_walk_hz_per_sqrt_s = 0.0;  // [0.6e-4, 1.0e-4] Hz/sqrt(s)

  // Hard profile only (all 0 in the easy profile; docs/SIMULATOR.md "The
  // hard profile"), drawn from a stream of their own after everything above.
  // Relative change of the monitor's gain per kelvin of the block
  // (photodiode responsivity and transimpedance), ±[50, 300] ppm/K.
  double monitor_tempco_per_k = 0.0;
  // Stationary std of each pole of the flicker bias wander (sim/flicker.h),
  // [0.004, 0.006] Hz.
  double flicker_pole_std_hz = 0.0;
  // Hop-to-hop variation of a neighbour mode's detuning: each visit scales
  // δ_m by 1 + U(-spread, spread); 0.3.
  double hop_size_spread = 0.0;
};

// The gyro with this serial: FNV-1a-64 of the serial (mixed with a constant
// that keeps it apart from the noise seeds) seeds a std::mt19937_64 from which
// every field is drawn in a fixed order. Any string is accepted
// (Simulate() validates serials); the same serial always yields bit-identical
// parameters, different serials almost surely differ.
// kHard keeps every easy field bit for bit and draws the hard-only fields
// (and the modes' extra curvature) from a second stream of the serial.
GyroParams ParamsForSerial(std::string_view serial, SimProfile profile = SimProfile::kEasy);

}  // namespace gyrocomp::sim

#endif  // GYROCOMP_SIM_GYRO_PARAMS_H_
