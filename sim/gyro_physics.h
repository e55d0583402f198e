#ifndef GYROCOMP_SIM_GYRO_PHYSICS_H_
#define GYROCOMP_SIM_GYRO_PHYSICS_H_

#include "sim/gyro_params.h"

namespace gyrocomp::sim {

// Reference ambient temperature of the bench, deg C. The warm reference block
// temperature is kReferenceAmbientC + block_rise_k.
inline constexpr double kReferenceAmbientC = 22.0;

// Environment held constant over one integration interval.
struct PhysicsInputs {
  double current_ma = 0.0;  // commanded total discharge current, mA
  double ambient_c = 0.0;   // chamber/room air temperature, deg C
  int mode = 0;             // locked longitudinal mode, [0, kNumModes)
  // Hard profile: this visit's detuning of the mode, δ = δ_m hop_scale, with
  // c = k1 δ + k2 δ² + ε_m hop_scale (the Lamb curve at the new detuning).
  // 1 (the mode as drawn) for mode 0 and in the easy profile.
  double hop_scale = 1.0;
};

// Slow state of one gyro.
struct PhysicsState {
  double since_ignition_s = 0.0;
  double bore_c = 0.0;          // discharge bore / gas, deg C
  double block_c = 0.0;         // glass-ceramic block, deg C
  double mount_c = 0.0;         // mount, follows ambient with mount_tau_s
  double current_lag_ma = 0.0;  // current as seen by the gain (first-order lag)
};

// What the bench would see with perfect instruments at one instant.
struct Observables {
  double intensity_rel = 0.0;         // x = I/I0 - 1
  double intensity_v = 0.0;           // I0 (1 + x)
  double block_rate_k_per_min = 0.0;  // r = dT_block/dt
  double drift_hz = 0.0;              // deterministic bias response
};

// The deterministic physics of one gyro (see GyroParams for the equations).
//
// Thermal network, heat P = V * i (W) injected into the bore:
//   C_b dT_b/dt = P - (T_b - T_k)/θ_bk
//   C_k dT_k/dt = (T_b - T_k)/θ_bk - (T_k - T_m)/θ_km
//       dT_m/dt = (T_a - T_m)/τ_m
// with θ_km = block_rise_k / P_nom, θ_bk = bore_gradient_k / P_nom,
// C_b + C_k = block_tau_s / θ_km (so the slow, warm-up time constant is
// about block_tau_s), C_b = bore_heat_fraction (C_b + C_k), and the warm
// steady state
// at nominal current is T_k = T_m + block_rise_k, T_b = T_k + bore_gradient_k.
// The block's internal stress follows its heating rate r (a block heated from
// inside is non-uniform in proportion to dT/dt).
//
// Immutable after construction; safe to share between threads.
class GyroPhysics {
 public:
  explicit GyroPhysics(const GyroParams& params);

  // Cold gyro at ignition: every node at `ambient_c`, no time elapsed.
  PhysicsState ColdStart(double ambient_c) const;
  // Long after ignition at nominal current with the mount at `ambient_c`:
  // the steady state of the network.
  PhysicsState WarmSteadyState(double ambient_c, double since_ignition_s) const;

  // Integrates the state over dt_s with `inputs` held constant (RK4 substeps
  // of at most 0.1 s for the thermal nodes, exact exponential for the
  // current lag). REQUIRES: dt_s > 0.
  void Advance(const PhysicsInputs& inputs, double dt_s, PhysicsState& state) const;

  Observables Observe(const PhysicsState& state, const PhysicsInputs& inputs) const;

  // The deterministic drift law at relative intensity x (any x: the true
  // one, or one read off a monitor), block temperature block_c and heating
  // rate r in the mode and visit of `inputs`:
  //   b0 + c + k_m u + (k2 + κ_m) u² + β_T ΔT + s1 r + s2 r²,  u = x - δ.
  // Observe() uses it with the true x.
  double DriftLaw(double intensity_rel, double block_c, double block_rate_k_per_min,
                  const PhysicsInputs& inputs) const;

  // The mode as locked in this visit (hop_scale applied).
  LongitudinalMode VisitMode(const PhysicsInputs& inputs) const;

  // The warm block temperature at the reference ambient, deg C.
  double block_reference_c() const { return block_reference_c_; }

  const GyroParams& params() const { return params_; }

 private:
  struct Rates {
    double bore_c_per_s;
    double block_c_per_s;
    double mount_c_per_s;
  };
  Rates ThermalRates(double bore_c, double block_c, double mount_c,
                     const PhysicsInputs& inputs) const;

  GyroParams params_;
  double theta_block_k_per_w_;  // θ_km
  double theta_bore_k_per_w_;   // θ_bk
  double cap_block_j_per_k_;    // C_k
  double cap_bore_j_per_k_;     // C_b
  double block_reference_c_;    // warm block at kReferenceAmbientC
};

}  // namespace gyrocomp::sim

#endif  // GYROCOMP_SIM_GYRO_PHYSICS_H_
