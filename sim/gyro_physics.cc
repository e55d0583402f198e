#include "sim/gyro_physics.h"

#include <algorithm>
#include <cmath>

namespace gyrocomp::sim {
namespace {

constexpr double kMaxSubstepS = 0.1;

double HeatW(const GyroParams& p, double current_ma) {
  return p.discharge_voltage_v * current_ma * 1e-3;
}

}  // namespace

GyroPhysics::GyroPhysics(const GyroParams& params) : params_(params) {
  const double heat_nominal_w = HeatW(params_, params_.current_nominal_ma);
  theta_block_k_per_w_ = params_.block_rise_k / heat_nominal_w;
  theta_bore_k_per_w_ = params_.bore_gradient_k / heat_nominal_w;
  // The slow (warm-up) time constant is about (C_b + C_k) θ_km = block_tau_s;
  // the fast one, bore against block, about C_b θ_bk (a few seconds).
  const double cap_total_j_per_k = params_.block_tau_s / theta_block_k_per_w_;
  cap_bore_j_per_k_ = params_.bore_heat_fraction * cap_total_j_per_k;
  cap_block_j_per_k_ = cap_total_j_per_k - cap_bore_j_per_k_;
  block_reference_c_ = kReferenceAmbientC + params_.block_rise_k;
}

PhysicsState GyroPhysics::ColdStart(double ambient_c) const {
  PhysicsState s;
  s.since_ignition_s = 0.0;
  s.bore_c = s.block_c = s.mount_c = ambient_c;
  // The discharge current is set at ignition; its effect on gain is part of
  // the ignition transient, not of the current lag.
  s.current_lag_ma = params_.current_nominal_ma;
  return s;
}

PhysicsState GyroPhysics::WarmSteadyState(double ambient_c, double since_ignition_s) const {
  PhysicsState s;
  s.since_ignition_s = since_ignition_s;
  s.mount_c = ambient_c;
  s.block_c = ambient_c + params_.block_rise_k;
  s.bore_c = s.block_c + params_.bore_gradient_k;
  s.current_lag_ma = params_.current_nominal_ma;
  return s;
}

GyroPhysics::Rates GyroPhysics::ThermalRates(double bore_c, double block_c, double mount_c,
                                             const PhysicsInputs& in) const {
  const double bore_to_block_w = (bore_c - block_c) / theta_bore_k_per_w_;
  const double block_to_mount_w = (block_c - mount_c) / theta_block_k_per_w_;
  Rates r;
  r.bore_c_per_s = (HeatW(params_, in.current_ma) - bore_to_block_w) / cap_bore_j_per_k_;
  r.block_c_per_s = (bore_to_block_w - block_to_mount_w) / cap_block_j_per_k_;
  r.mount_c_per_s = (in.ambient_c - mount_c) / params_.mount_tau_s;
  return r;
}

void GyroPhysics::Advance(const PhysicsInputs& in, double dt_s, PhysicsState& s) const {
  const int substeps = std::max(1, static_cast<int>(std::ceil(dt_s / kMaxSubstepS)));
  const double h = dt_s / substeps;
  // First-order lag, exact for a constant input: y += (u - y)(1 - e^{-h/τ}).
  const double lag_gain = -std::expm1(-h / params_.current_lag_s);
  for (int k = 0; k < substeps; ++k) {
    // Classical RK4 on (T_b, T_k, T_m).
    const Rates k1 = ThermalRates(s.bore_c, s.block_c, s.mount_c, in);
    const Rates k2 =
        ThermalRates(s.bore_c + 0.5 * h * k1.bore_c_per_s, s.block_c + 0.5 * h * k1.block_c_per_s,
                     s.mount_c + 0.5 * h * k1.mount_c_per_s, in);
    const Rates k3 =
        ThermalRates(s.bore_c + 0.5 * h * k2.bore_c_per_s, s.block_c + 0.5 * h * k2.block_c_per_s,
                     s.mount_c + 0.5 * h * k2.mount_c_per_s, in);
    const Rates k4 = ThermalRates(s.bore_c + h * k3.bore_c_per_s, s.block_c + h * k3.block_c_per_s,
                                  s.mount_c + h * k3.mount_c_per_s, in);
    s.bore_c += h / 6.0 *
                (k1.bore_c_per_s + 2.0 * k2.bore_c_per_s + 2.0 * k3.bore_c_per_s + k4.bore_c_per_s);
    s.block_c +=
        h / 6.0 *
        (k1.block_c_per_s + 2.0 * k2.block_c_per_s + 2.0 * k3.block_c_per_s + k4.block_c_per_s);
    s.mount_c +=
        h / 6.0 *
        (k1.mount_c_per_s + 2.0 * k2.mount_c_per_s + 2.0 * k3.mount_c_per_s + k4.mount_c_per_s);
    s.current_lag_ma += (in.current_ma - s.current_lag_ma) * lag_gain;
  }
  s.since_ignition_s += dt_s;
}

LongitudinalMode GyroPhysics::VisitMode(const PhysicsInputs& in) const {
  const GyroParams& p = params_;
  LongitudinalMode mode = p.modes[in.mode];
  if (in.hop_scale == 1.0) return mode;
  const double d = mode.intensity_offset_rel * in.hop_scale;
  mode.intensity_offset_rel = d;
  mode.bias_offset_hz = p.lamb_hz * d + p.lamb2_hz * d * d + mode.own_offset_hz * in.hop_scale;
  return mode;
}

double GyroPhysics::DriftLaw(double intensity_rel, double block_c, double r,
                             const PhysicsInputs& in) const {
  const GyroParams& p = params_;
  const LongitudinalMode mode = VisitMode(in);
  const double dt_k = block_c - block_reference_c_;
  // drift = b0 + c_m + k_m u + (k2 + κ_m) u² + β_T ΔT + s1 r + s2 r²,
  // u = x - δ_m (κ_m = 0 in the easy profile: k2 + 0 is k2 exactly).
  const double u = intensity_rel - mode.intensity_offset_rel;
  return p.null_bias_hz + mode.bias_offset_hz + mode.lamb_hz * u +
         (p.lamb2_hz + mode.extra_curvature_hz) * u * u + p.bias_per_k_hz * dt_k +
         p.stress_hz_per_k_min * r + p.stress2_hz_per_k_min2 * r * r;
}

Observables GyroPhysics::Observe(const PhysicsState& s, const PhysicsInputs& in) const {
  const GyroParams& p = params_;
  const LongitudinalMode mode = VisitMode(in);
  const double dt_k = s.block_c - block_reference_c_;
  const double di_ma = s.current_lag_ma - p.current_nominal_ma;
  const double ignition_rel =
      p.ignition_gain_rel * std::exp(-s.since_ignition_s / p.ignition_tau_s);

  Observables o;
  // x = δ_m - g e^{-t/τ_g} + a_i Δi + a_i2 Δi² + a_T ΔT + a_T2 ΔT²
  o.intensity_rel = mode.intensity_offset_rel - ignition_rel + p.intensity_per_ma * di_ma +
                    p.intensity_per_ma2 * di_ma * di_ma + p.intensity_per_k * dt_k +
                    p.intensity_per_k2 * dt_k * dt_k;
  o.intensity_v = p.intensity_nominal_v * (1.0 + o.intensity_rel);

  const Rates rates = ThermalRates(s.bore_c, s.block_c, s.mount_c, in);
  o.block_rate_k_per_min = 60.0 * rates.block_c_per_s;
  o.drift_hz = DriftLaw(o.intensity_rel, s.block_c, o.block_rate_k_per_min, in);
  return o;
}

}  // namespace gyrocomp::sim
