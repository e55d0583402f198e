#include "sim/gyro_params.h"

#include <cmath>
#include <string>

#include "gtest/gtest.h"

namespace gyrocomp::sim {
namespace {

void ExpectIdentical(const GyroParams& a, const GyroParams& b) {
  EXPECT_EQ(a.serial, b.serial);
  EXPECT_EQ(a.intensity_nominal_v, b.intensity_nominal_v);
  EXPECT_EQ(a.intensity_read_noise_v, b.intensity_read_noise_v);
  EXPECT_EQ(a.lamb_hz, b.lamb_hz);
  EXPECT_EQ(a.lamb2_hz, b.lamb2_hz);
  EXPECT_EQ(a.ignition_gain_rel, b.ignition_gain_rel);
  EXPECT_EQ(a.block_tau_s, b.block_tau_s);
  EXPECT_EQ(a.intensity_per_k, b.intensity_per_k);
  EXPECT_EQ(a.stress_hz_per_k_min, b.stress_hz_per_k_min);
  EXPECT_EQ(a.white_noise_hz, b.white_noise_hz);
  EXPECT_EQ(a.random_walk_hz_per_sqrt_s, b.random_walk_hz_per_sqrt_s);
  for (int m = 0; m < kNumModes; ++m) {
    EXPECT_EQ(a.modes[m].intensity_offset_rel, b.modes[m].intensity_offset_rel);
    EXPECT_EQ(a.modes[m].bias_offset_hz, b.modes[m].bias_offset_hz);
    EXPECT_EQ(a.modes[m].lamb_hz, b.modes[m].lamb_hz);
  }
}

TEST(ParamsForSerialTest, SameSerialIsTheSameGyro) {
  ExpectIdentical(ParamsForSerial("4FLG-0001"), ParamsForSerial("4FLG-0001"));
}

TEST(ParamsForSerialTest, DifferentSerialsAreDifferentGyros) {
  const GyroParams a = ParamsForSerial("4FLG-0001");
  const GyroParams b = ParamsForSerial("4FLG-0002");
  EXPECT_NE(a.lamb_hz, b.lamb_hz);
  EXPECT_NE(a.intensity_nominal_v, b.intensity_nominal_v);
  EXPECT_NE(a.block_tau_s, b.block_tau_s);
  EXPECT_NE(a.modes[1].bias_offset_hz, b.modes[1].bias_offset_hz);
}

// Every draw stays in its documented range, over many serials.
TEST(ParamsForSerialTest, DrawsStayInDocumentedRanges) {
  for (int i = 0; i < 300; ++i) {
    const std::string serial = "SN" + std::to_string(i);
    const GyroParams p = ParamsForSerial(serial);
    SCOPED_TRACE(serial);
    EXPECT_EQ(p.serial, serial);
    EXPECT_GE(p.intensity_nominal_v, 2.0);
    EXPECT_LT(p.intensity_nominal_v, 3.0);
    EXPECT_GE(p.intensity_read_noise_v / p.intensity_nominal_v, 1e-6);
    EXPECT_LT(p.intensity_read_noise_v / p.intensity_nominal_v, 2e-6);
    EXPECT_GE(p.lamb_hz, 15.0);
    EXPECT_LT(p.lamb_hz, 25.0);
    EXPECT_GE(std::fabs(p.lamb2_hz) / p.lamb_hz, 15.0);
    EXPECT_LT(std::fabs(p.lamb2_hz) / p.lamb_hz, 25.0);
    EXPECT_GE(p.ignition_gain_rel, 0.005);
    EXPECT_LT(p.ignition_gain_rel, 0.009);
    EXPECT_GE(p.current_nominal_ma, 1.2);
    EXPECT_LT(p.current_nominal_ma, 1.8);
    EXPECT_GE(p.block_tau_s, 120.0);
    EXPECT_LT(p.block_tau_s, 200.0);
    // The warm-up intensity fall w = -a_T * block_rise_k.
    const double warmup_fall = -p.intensity_per_k * p.block_rise_k;
    EXPECT_GE(warmup_fall, 0.018 - 1e-12);
    EXPECT_LT(warmup_fall, 0.024 + 1e-12);
    // Thermal terms reinforce the warm-up drift: signs tied to k1 > 0.
    EXPECT_LT(p.bias_per_k_hz, 0.0);
    EXPECT_GT(p.stress_hz_per_k_min, 0.0);
    EXPECT_GT(p.stress2_hz_per_k_min2, 0.0);
    EXPECT_GE(p.white_noise_hz, 0.0045);
    EXPECT_LT(p.white_noise_hz, 0.0065);
    EXPECT_GE(p.random_walk_hz_per_sqrt_s, 0.6e-4);
    EXPECT_LT(p.random_walk_hz_per_sqrt_s, 1.0e-4);
    EXPECT_GE(p.ignition_tau_s, 25.0);
    EXPECT_LT(p.ignition_tau_s, 50.0);
  }
}

TEST(ParamsForSerialTest, ModesAreSeparatedAndOneNeighbourFlips) {
  for (int i = 0; i < 300; ++i) {
    const GyroParams p = ParamsForSerial("SN" + std::to_string(i));
    EXPECT_EQ(p.modes[0].intensity_offset_rel, 0.0);
    EXPECT_EQ(p.modes[0].bias_offset_hz, 0.0);
    EXPECT_EQ(p.modes[0].lamb_hz, p.lamb_hz);
    // Neighbours sit 0.3 % to 0.4 % of I0 below and above mode 0; the bias
    // step follows the Lamb curve to within 0.02 Hz.
    EXPECT_LE(p.modes[1].intensity_offset_rel, -0.003);
    EXPECT_GE(p.modes[1].intensity_offset_rel, -0.004);
    EXPECT_GE(p.modes[2].intensity_offset_rel, 0.003);
    EXPECT_LE(p.modes[2].intensity_offset_rel, 0.004);
    for (int m = 1; m < kNumModes; ++m) {
      const double d = p.modes[m].intensity_offset_rel;
      EXPECT_NEAR(p.modes[m].bias_offset_hz, p.lamb_hz * d + p.lamb2_hz * d * d, 0.02);
      EXPECT_GE(std::fabs(p.modes[m].lamb_hz), 0.8 * p.lamb_hz);
      EXPECT_LT(std::fabs(p.modes[m].lamb_hz), 1.5 * p.lamb_hz);
    }
    // Exactly one neighbour couples with the opposite sign to mode 0.
    EXPECT_LT(p.modes[1].lamb_hz * p.modes[2].lamb_hz, 0.0);
  }
}

}  // namespace
}  // namespace gyrocomp::sim
