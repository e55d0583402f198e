#include "sim/schedule.h"

#include <cmath>
#include <vector>

#include "gtest/gtest.h"
#include "sim/gyro_params.h"
#include "sim/rng.h"

namespace gyrocomp::sim {
namespace {

TEST(SpreadEventTimesTest, EventsAreOrderedSpacedAndClearOfTheEnds) {
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    Rng rng(seed);
    const double duration_s = 3600.0;
    const int count = 5;
    const std::vector<double> t = SpreadEventTimes(count, duration_s, rng);
    ASSERT_EQ(t.size(), 5u);
    const double slot_s = (duration_s - 2 * kEventMarginS) / count;
    EXPECT_GE(t.front(), kEventMarginS + 0.25 * slot_s);
    EXPECT_LE(t.back(), duration_s - kEventMarginS - 0.25 * slot_s);
    for (std::size_t k = 1; k < t.size(); ++k) {
      EXPECT_GE(t[k] - t[k - 1], 0.5 * slot_s);
    }
  }
  Rng rng(1);
  EXPECT_TRUE(SpreadEventTimes(0, 3600.0, rng).empty());
}

TEST(BuildScheduleTest, ModeHopsGoToANeighbourAndBack) {
  const GyroParams p = ParamsForSerial("4FLG-0001");
  Rng events(3), ambient(4);
  const Schedule s = BuildSchedule(p, Scenario::kModeHop, 3600, 1.0, 5, events, ambient);
  ASSERT_EQ(s.event_indices.size(), 5u);
  ASSERT_EQ(s.mode.size(), 3600u);
  EXPECT_EQ(s.mode[0], 0);
  int changes = 0;
  for (std::size_t n = 1; n < s.mode.size(); ++n) {
    if (s.mode[n] == s.mode[n - 1]) continue;
    ++changes;
    // One free spectral range per hop: always to or from mode 0.
    EXPECT_TRUE(s.mode[n] == 0 || s.mode[n - 1] == 0);
    EXPECT_EQ(n, s.event_indices[changes - 1]);
  }
  EXPECT_EQ(changes, 5);
  for (const double i : s.current_ma) EXPECT_EQ(i, p.current_nominal_ma);
}

TEST(BuildScheduleTest, CurrentStepsAreBoundedAndDistinct) {
  const GyroParams p = ParamsForSerial("4FLG-0002");
  Rng events(5), ambient(6);
  const Schedule s = BuildSchedule(p, Scenario::kCurrentStep, 3600, 1.0, 6, events, ambient);
  ASSERT_EQ(s.event_indices.size(), 6u);
  EXPECT_EQ(s.current_ma[0], p.current_nominal_ma);
  int changes = 0;
  for (std::size_t n = 1; n < s.current_ma.size(); ++n) {
    const double offset = std::fabs(s.current_ma[n] - p.current_nominal_ma);
    if (n >= s.event_indices[0]) {
      EXPECT_GE(offset, 0.1 - 1e-12);
      EXPECT_LE(offset, 0.25 + 1e-12);
    }
    if (s.current_ma[n] != s.current_ma[n - 1]) {
      ++changes;
      EXPECT_GE(std::fabs(s.current_ma[n] - s.current_ma[n - 1]), 0.1 - 1e-12);
    }
  }
  EXPECT_EQ(changes, 6);
  for (const int m : s.mode) EXPECT_EQ(m, 0);
}

TEST(BuildScheduleTest, AmbientIsNearReferenceAndSmoothlyWandering) {
  const GyroParams p = ParamsForSerial("4FLG-0003");
  Rng events(7), ambient(8);
  const Schedule s = BuildSchedule(p, Scenario::kStartup, 3600, 1.0, 0, events, ambient);
  EXPECT_TRUE(s.event_indices.empty());
  for (std::size_t n = 0; n < s.ambient_c.size(); ++n) {
    // Mean within ±0.3 K of the reference, wander std <= 0.4 K.
    EXPECT_NEAR(s.ambient_c[n], 22.0, 2.0);
    if (n > 0) {
      EXPECT_LT(std::fabs(s.ambient_c[n] - s.ambient_c[n - 1]), 0.1);
    }
  }
}

}  // namespace
}  // namespace gyrocomp::sim
