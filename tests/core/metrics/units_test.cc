#include "core/metrics/units.h"

#include <cmath>
#include <limits>
#include <random>

#include "gtest/gtest.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::StatusIs;

TEST(UnitsTest, WorkedExampleIsExact) {
  // 0.5 arcsec/pulse: 1 °/h = 1 arcsec/s gives 2 pulses/s, S = 2 Hz per °/h.
  GYRO_ASSERT_OK_AND_ASSIGN(ScaleFactor s, ScaleFactor::FromArcsecPerPulse(0.5));
  EXPECT_EQ(s.hz_per_deg_per_h(), 2.0);
  EXPECT_EQ(s.arcsec_per_pulse(), 0.5);
  EXPECT_EQ(s.DegPerHour(0.01), 0.005);
  EXPECT_EQ(s.Hz(0.005), 0.01);
  // N = 0.12 Hz·√s: σ(1 h) = 0.12/60 Hz = 0.002 Hz = 0.001 °/h, so
  // N = 0.001 °/√h.
  EXPECT_DOUBLE_EQ(s.ArwDegPerSqrtHour(0.12), 0.001);
  // K = 1e-5 Hz/√s: σ(3 h) = 1e-5 · √3600 Hz = 6e-4 Hz = 3e-4 °/h.
  EXPECT_DOUBLE_EQ(s.RrwDegPerHourPerSqrtHour(1e-5), 3e-4);
  // R = 1e-6 Hz/s = 3.6e-3 Hz/h = 1.8e-3 °/h per hour.
  EXPECT_DOUBLE_EQ(s.RampDegPerHourPerHour(1e-6), 1.8e-3);
}

TEST(UnitsTest, BothFormsAgree) {
  GYRO_ASSERT_OK_AND_ASSIGN(ScaleFactor a, ScaleFactor::FromArcsecPerPulse(1.6));
  GYRO_ASSERT_OK_AND_ASSIGN(ScaleFactor b, ScaleFactor::FromHzPerDegPerHour(1.0 / 1.6));
  EXPECT_EQ(a.hz_per_deg_per_h(), b.hz_per_deg_per_h());
}

// Hz -> °/h -> Hz and arcsec/pulse -> Hz per °/h -> arcsec/pulse: exact for
// power-of-two scale factors, within one rounding (0.5 ulp each way) for
// any other.
TEST(UnitsTest, RoundTripsBothWays) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> log_scale(-3.0, 3.0);
  std::uniform_real_distribution<double> log_value(-9.0, 3.0);
  constexpr double kTwoRoundings = 2.0 * std::numeric_limits<double>::epsilon();
  for (int i = 0; i < 10000; ++i) {
    const double w = std::pow(10.0, log_scale(rng));
    GYRO_ASSERT_OK_AND_ASSIGN(ScaleFactor s, ScaleFactor::FromArcsecPerPulse(w));
    EXPECT_NEAR(s.arcsec_per_pulse(), w, kTwoRoundings * w);
    const double hz = std::pow(10.0, log_value(rng));
    EXPECT_NEAR(s.Hz(s.DegPerHour(hz)), hz, kTwoRoundings * hz);
    const double deg = std::pow(10.0, log_value(rng));
    EXPECT_NEAR(s.DegPerHour(s.Hz(deg)), deg, kTwoRoundings * deg);
  }
  for (double p2 : {0.125, 0.5, 1.0, 4.0, 1024.0}) {
    GYRO_ASSERT_OK_AND_ASSIGN(ScaleFactor s, ScaleFactor::FromHzPerDegPerHour(p2));
    for (double hz : {0.1, 0.3, 1e-7, 12345.678}) {
      EXPECT_EQ(s.Hz(s.DegPerHour(hz)), hz);
    }
    EXPECT_EQ(1.0 / s.arcsec_per_pulse(), p2);
  }
}

TEST(UnitsTest, RejectsNonPositive) {
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_THAT(ScaleFactor::FromHzPerDegPerHour(bad),
                StatusIs(absl::StatusCode::kInvalidArgument));
    EXPECT_THAT(ScaleFactor::FromArcsecPerPulse(bad), StatusIs(absl::StatusCode::kInvalidArgument));
  }
  EXPECT_THAT(ScaleFactor::FromArcsecPerPulse(1e-320),
              StatusIs(absl::StatusCode::kInvalidArgument));
}

}  // namespace
}  // namespace gyrocomp
