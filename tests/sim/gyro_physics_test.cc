#include "sim/gyro_physics.h"

#include <algorithm>
#include <cmath>

#include "gtest/gtest.h"
#include "sim/gyro_params.h"

namespace gyrocomp::sim {
namespace {

class GyroPhysicsTest : public ::testing::Test {
 protected:
  GyroPhysicsTest() : params_(ParamsForSerial("4FLG-0001")), physics_(params_) {}

  PhysicsInputs Nominal(int mode = 0) const {
    return PhysicsInputs{params_.current_nominal_ma, kReferenceAmbientC, mode};
  }

  GyroParams params_;
  GyroPhysics physics_;
};

TEST_F(GyroPhysicsTest, WarmSteadyStateIsStationary) {
  PhysicsState s = physics_.WarmSteadyState(kReferenceAmbientC, 3600.0);
  const PhysicsState before = s;
  physics_.Advance(Nominal(), 600.0, s);
  EXPECT_NEAR(s.bore_c, before.bore_c, 1e-9);
  EXPECT_NEAR(s.block_c, before.block_c, 1e-9);
  EXPECT_NEAR(s.mount_c, before.mount_c, 1e-9);
  EXPECT_NEAR(s.current_lag_ma, before.current_lag_ma, 1e-12);
  EXPECT_DOUBLE_EQ(s.since_ignition_s, 4200.0);
  EXPECT_NEAR(s.block_c, kReferenceAmbientC + params_.block_rise_k, 1e-9);
  EXPECT_NEAR(s.bore_c - s.block_c, params_.bore_gradient_k, 1e-9);
}

// Warm, at the reference ambient: x = δ_m and drift = b0 + c_m exactly.
TEST_F(GyroPhysicsTest, WarmReferenceObservablesAreTheModeOffsets) {
  const PhysicsState s = physics_.WarmSteadyState(kReferenceAmbientC, 3600.0);
  for (int m = 0; m < kNumModes; ++m) {
    const Observables o = physics_.Observe(s, Nominal(m));
    EXPECT_NEAR(o.intensity_rel, params_.modes[m].intensity_offset_rel, 1e-12);
    EXPECT_NEAR(o.intensity_v,
                params_.intensity_nominal_v * (1.0 + params_.modes[m].intensity_offset_rel), 1e-12);
    EXPECT_NEAR(o.block_rate_k_per_min, 0.0, 1e-9);
    EXPECT_NEAR(o.drift_hz, params_.null_bias_hz + params_.modes[m].bias_offset_hz, 1e-9);
  }
}

TEST_F(GyroPhysicsTest, ColdStartWarmsUpWithinAboutTenMinutes) {
  PhysicsState s = physics_.ColdStart(kReferenceAmbientC);
  const double rise_k = params_.block_rise_k;
  // Heat goes into the bore first: the block's heating rate starts at zero,
  // peaks, then decays.
  const Observables o0 = physics_.Observe(s, Nominal());
  EXPECT_NEAR(o0.block_rate_k_per_min, 0.0, 1e-12);
  physics_.Advance(Nominal(), 60.0, s);
  const double rate_1min = physics_.Observe(s, Nominal()).block_rate_k_per_min;
  EXPECT_GT(rate_1min, 0.5);
  physics_.Advance(Nominal(), 540.0, s);  // t = 600 s
  const double settled = (s.block_c - kReferenceAmbientC) / rise_k;
  EXPECT_GT(settled, 0.9);
  EXPECT_LT(settled, 0.999);
  EXPECT_LT(physics_.Observe(s, Nominal()).block_rate_k_per_min, rate_1min);
  physics_.Advance(Nominal(), 3000.0, s);  // t = 1 h
  EXPECT_NEAR(s.block_c, kReferenceAmbientC + rise_k, 1e-3 * rise_k);
}

// Start-up intensity: the ignition gain transient is an exact
// -g e^{-t/τ_g} on top of the thermal response, and the warm-up loss makes
// the intensity fall by more than 1 % of I0 over the first ten minutes.
TEST_F(GyroPhysicsTest, StartupIntensityHasIgnitionTransientAndWarmupFall) {
  GyroParams no_ignition = params_;
  no_ignition.ignition_gain_rel = 0.0;
  const GyroPhysics thermal_only(no_ignition);
  PhysicsState s = physics_.ColdStart(kReferenceAmbientC);
  PhysicsState s_thermal = thermal_only.ColdStart(kReferenceAmbientC);
  double x_max = -1.0;
  for (int t = 0; t <= 600; ++t) {
    const double x = physics_.Observe(s, Nominal()).intensity_rel;
    const double x_thermal = thermal_only.Observe(s_thermal, Nominal()).intensity_rel;
    ASSERT_NEAR(x - x_thermal, -params_.ignition_gain_rel * std::exp(-t / params_.ignition_tau_s),
                1e-12)
        << "t = " << t;
    x_max = std::max(x_max, x);
    physics_.Advance(Nominal(), 1.0, s);
    thermal_only.Advance(Nominal(), 1.0, s_thermal);
  }
  EXPECT_GT(x_max - physics_.Observe(s, Nominal()).intensity_rel, 0.01);
}

// RK4 with 0.1 s substeps: one 10 s call equals a hundred 0.1 s calls.
TEST_F(GyroPhysicsTest, AdvanceIsConsistentAcrossStepSizes) {
  PhysicsState coarse = physics_.ColdStart(kReferenceAmbientC);
  PhysicsState fine = coarse;
  PhysicsInputs in = Nominal();
  in.current_ma += 0.2;
  physics_.Advance(in, 10.0, coarse);
  for (int i = 0; i < 100; ++i) physics_.Advance(in, 0.1, fine);
  EXPECT_NEAR(coarse.block_c, fine.block_c, 1e-9);
  EXPECT_NEAR(coarse.bore_c, fine.bore_c, 1e-9);
  EXPECT_NEAR(coarse.current_lag_ma, fine.current_lag_ma, 1e-12);
  EXPECT_NEAR(coarse.since_ignition_s, 10.0, 1e-12);
}

// A current step: the lagged current moves with current_lag_s, the intensity
// follows with a_i, and the heat warms the block slowly.
TEST_F(GyroPhysicsTest, CurrentStepMovesIntensityThenBlock) {
  PhysicsState s = physics_.WarmSteadyState(kReferenceAmbientC, 3600.0);
  PhysicsInputs in = Nominal();
  in.current_ma += 0.2;
  physics_.Advance(in, params_.current_lag_s, s);
  EXPECT_NEAR(s.current_lag_ma - params_.current_nominal_ma, 0.2 * (1.0 - std::exp(-1.0)), 1e-9);
  physics_.Advance(in, 1800.0, s);
  const Observables o = physics_.Observe(s, in);
  const double heat_ratio = (params_.current_nominal_ma + 0.2) / params_.current_nominal_ma;
  EXPECT_NEAR(s.block_c - kReferenceAmbientC, params_.block_rise_k * heat_ratio, 0.01);
  const double dt_k = s.block_c - kReferenceAmbientC - params_.block_rise_k;
  const double expected_x = params_.intensity_per_ma * 0.2 + params_.intensity_per_ma2 * 0.04 +
                            params_.intensity_per_k * dt_k + params_.intensity_per_k2 * dt_k * dt_k;
  EXPECT_NEAR(o.intensity_rel, expected_x, 1e-6);
}

}  // namespace
}  // namespace gyrocomp::sim
