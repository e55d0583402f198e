#include "sim/ageing.h"

#include <cmath>
#include <cstddef>

#include "gtest/gtest.h"
#include "sim/simulator.h"

namespace gyrocomp::sim {
namespace {

TEST(AgeingTest, CouplingChangeScalesEveryIntensityCoupling) {
  const GyroParams p = ParamsForSerial("AGE-0001");
  const GyroParams a = Aged(p, {.coupling_change = 0.3});
  EXPECT_EQ(a.serial, p.serial);
  EXPECT_DOUBLE_EQ(a.lamb_hz, 1.3 * p.lamb_hz);
  EXPECT_DOUBLE_EQ(a.lamb2_hz, 1.3 * p.lamb2_hz);
  for (int m = 0; m < kNumModes; ++m) {
    EXPECT_DOUBLE_EQ(a.modes[m].lamb_hz, 1.3 * p.modes[m].lamb_hz);
    EXPECT_DOUBLE_EQ(a.modes[m].bias_offset_hz, 1.3 * p.modes[m].bias_offset_hz);
    EXPECT_DOUBLE_EQ(a.modes[m].intensity_offset_rel, p.modes[m].intensity_offset_rel);
  }
  EXPECT_DOUBLE_EQ(a.bias_per_k_hz, p.bias_per_k_hz);  // thermal terms unchanged
  EXPECT_DOUBLE_EQ(a.null_bias_hz, p.null_bias_hz);
}

TEST(AgeingTest, NoAgeingIsTheSameRecordBitForBit) {
  const GyroParams p = ParamsForSerial("AGE-0002");
  const SimulatedRecord a = *SimulateGyro(p, Scenario::kStartup, 3);
  const SimulatedRecord b = *SimulateGyro(Aged(p, {}), Scenario::kStartup, 3);
  EXPECT_EQ(a.record.intensity_v, b.record.intensity_v);
  EXPECT_EQ(a.record.bias_hz, b.record.bias_hz);
}

TEST(AgeingTest, StrongerCouplingMeansMoreDriftFromTheSameIntensity) {
  const GyroParams p = ParamsForSerial("AGE-0003");
  const SimulatedRecord a = *SimulateGyro(p, Scenario::kStartup, 4);
  const SimulatedRecord b = *SimulateGyro(Aged(p, {.coupling_change = 0.3}), Scenario::kStartup, 4);
  EXPECT_EQ(a.record.intensity_v, b.record.intensity_v);  // the light is the same
  EXPECT_NE(a.truth.drift_hz, b.truth.drift_hz);
}

TEST(AgeingTest, MonitorGainDriftScalesTheMeasuredIntensityOnly) {
  const GyroParams p = ParamsForSerial("AGE-0004");
  SimOptions o;
  o.noise_scale = 0.0;
  o.glitch_rate_per_sample = 0.0;
  o.duration_s = 7200.0;
  const SimulatedRecord a = *SimulateGyro(p, Scenario::kModeHop, 5, o);
  const SimulatedRecord b =
      *SimulateGyro(Aged(p, {.monitor_gain_drift_per_h = 1e-3}), Scenario::kModeHop, 5, o);
  EXPECT_EQ(a.truth.drift_hz, b.truth.drift_hz);
  const std::size_t last = a.record.size() - 1;
  const double hours = static_cast<double>(last) / 3600.0;
  EXPECT_NEAR(b.record.intensity_v[last] / a.record.intensity_v[last], 1.0 + 1e-3 * hours, 1e-12);
  EXPECT_DOUBLE_EQ(b.record.intensity_v[0], a.record.intensity_v[0]);
}

}  // namespace
}  // namespace gyrocomp::sim
