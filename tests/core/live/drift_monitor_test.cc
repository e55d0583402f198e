// DriftMonitor on synthetic streams whose true gain error is known.

#include "core/live/drift_monitor.h"

#include <cmath>
#include <cstdint>
#include <optional>
#include <random>

#include "core/live/sample_flags.h"
#include "gtest/gtest.h"

namespace gyrocomp {
namespace {

// A 1 s stream: the predicted drift p(t) steps by `step_hz` every
// `every_s` seconds (alternating sign), the compensated bias is
// gain * p(t) + white noise + random walk, so the model is off by `gain`.
struct Synthetic {
  double gain = 0.0;
  double step_hz = 0.05;
  int every_s = 300;
  double white_hz = 0.005;
  double walk_hz_per_sqrt_s = 1e-4;
  double bias_glitch_hz = 0.0;  // a spike every 97 s
  std::uint64_t seed = 1;
};

struct Outcome {
  int raised = 0;
  int cleared = 0;
  double first_raise_s = -1.0;
  DriftEvidence evidence;  // of the first raise
};

Outcome Stream(DriftMonitor& monitor, const Synthetic& s, int seconds, int t0 = 0) {
  std::mt19937_64 rng(s.seed);
  std::normal_distribution<double> normal;
  Outcome out;
  double walk = 0.0;
  for (int t = t0; t < t0 + seconds; ++t) {
    const int k = t / s.every_s;
    const double p = (k % 2 == 1) ? s.step_hz : 0.0;
    walk += s.walk_hz_per_sqrt_s * normal(rng);
    double c = 0.3 + s.gain * p + walk + s.white_hz * normal(rng);
    if (s.bias_glitch_hz != 0.0 && t % 97 == 50) c += s.bias_glitch_hz;
    const auto event = monitor.Add(t, c, p, t == t0 ? sample_flags::kWarmUp : 0u);
    if (!event) continue;
    if (event->raised) {
      if (out.raised++ == 0) {
        out.first_raise_s = t;
        out.evidence = event->evidence;
      }
    } else {
      ++out.cleared;
    }
  }
  return out;
}

TEST(DriftMonitorTest, HealthyStreamNeverAlarmsAndEstimatesZeroGain) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    DriftMonitor monitor(1.0);
    Synthetic s;
    s.seed = seed;
    const Outcome out = Stream(monitor, s, 24 * 3600);
    EXPECT_EQ(out.raised, 0) << "seed " << seed;
    EXPECT_NEAR(monitor.last().gain, 0.0, 3.0 * monitor.last().gain_se);
    EXPECT_EQ(monitor.last().blocks, 120);
  }
}

TEST(DriftMonitorTest, WrongGainIsAlarmedWithItsEvidence) {
  DriftMonitor monitor(1.0);
  Synthetic s;
  s.gain = 0.3;
  const Outcome out = Stream(monitor, s, 3600);
  ASSERT_EQ(out.raised, 1);
  EXPECT_LT(out.first_raise_s, 1800.0);
  EXPECT_TRUE(monitor.alarmed());
  EXPECT_NEAR(out.evidence.gain, 0.3, 0.05);
  EXPECT_GT(out.evidence.gain_se, 0.0);
  EXPECT_NEAR(out.evidence.z, (out.evidence.gain - 0.1) / out.evidence.gain_se, 1e-9);
  EXPECT_GE(out.evidence.z, 3.0);
  EXPECT_DOUBLE_EQ(out.evidence.threshold, 3.0);
  EXPECT_DOUBLE_EQ(out.evidence.tolerance, 0.1);
  EXPECT_GT(out.evidence.excitation_hz, 0.0);
  EXPECT_LT(out.evidence.window_start_t_s, out.evidence.window_end_t_s);
  EXPECT_EQ(monitor.alarms_raised(), 1);
}

TEST(DriftMonitorTest, NegativeGainAlarmsToo) {
  DriftMonitor monitor(1.0);
  Synthetic s;
  s.gain = -1.0;  // the predicted drift is not there at all
  const Outcome out = Stream(monitor, s, 3600);
  ASSERT_EQ(out.raised, 1);
  EXPECT_NEAR(out.evidence.gain, -1.0, 0.05);
}

TEST(DriftMonitorTest, GainWithinToleranceDoesNotAlarm) {
  DriftMonitor monitor(1.0);
  Synthetic s;
  s.gain = 0.05;
  EXPECT_EQ(Stream(monitor, s, 6 * 3600).raised, 0);
}

TEST(DriftMonitorTest, NoExcitationGivesNoVerdict) {
  DriftMonitor monitor(1.0);
  Synthetic s;
  s.gain = 1.0;
  s.step_hz = 0.0;
  EXPECT_EQ(Stream(monitor, s, 6 * 3600).raised, 0);
  EXPECT_EQ(monitor.last().blocks, 0);  // sum of squared changes is 0: no fit
}

TEST(DriftMonitorTest, BiasGlitchesAreNotEvidence) {
  DriftMonitor monitor(1.0);
  Synthetic s;
  s.bias_glitch_hz = 0.5;
  EXPECT_EQ(Stream(monitor, s, 6 * 3600).raised, 0);
  EXPECT_NEAR(monitor.last().gain, 0.0, 0.05);
}

TEST(DriftMonitorTest, OneBadEventAloneDoesNotAlarm) {
  // One step of the predicted drift that did not happen, in a stream
  // without other excitation: the window without that block says nothing.
  DriftMonitor monitor(1.0);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal;
  int raised = 0;
  for (int t = 0; t < 4 * 3600; ++t) {
    const double p = t >= 1000 ? 0.1 : 0.0;
    const auto event = monitor.Add(t, 0.005 * normal(rng), p, 0u);
    raised += event && event->raised ? 1 : 0;
  }
  EXPECT_EQ(raised, 0);
}

TEST(DriftMonitorTest, AlarmClearsWhenTheModelIsRightAgain) {
  DriftMonitor monitor(1.0);
  Synthetic bad;
  bad.gain = 0.5;
  ASSERT_EQ(Stream(monitor, bad, 3600).raised, 1);
  Synthetic good;
  good.seed = 2;
  const Outcome later = Stream(monitor, good, 6 * 3600, 3600);
  EXPECT_EQ(later.raised, 0);
  EXPECT_EQ(later.cleared, 1);
  EXPECT_FALSE(monitor.alarmed());
}

TEST(DriftMonitorTest, UntrustedSamplesAndGapsBreakTheChain) {
  // Every block holds a sample flagged out of range: no block differences,
  // no verdict, whatever the gain.
  DriftMonitor monitor(1.0);
  for (int t = 0; t < 6 * 3600; ++t) {
    const double p = (t / 300) % 2 == 1 ? 0.05 : 0.0;
    const std::uint32_t flags = t % 50 == 0 ? sample_flags::kIntensityOutOfRange : 0u;
    EXPECT_FALSE(monitor.Add(t, p, 2.0 * p, flags).has_value());
  }
  EXPECT_EQ(monitor.last().blocks, 0);
  DriftMonitor gaps(1.0);
  for (int t = 0; t < 6 * 3600; ++t) {
    const double p = (t / 300) % 2 == 1 ? 0.05 : 0.0;
    const std::uint32_t flags = t % 50 == 0 ? sample_flags::kGapBridged : 0u;
    EXPECT_FALSE(gaps.Add(t, 2.0 * p, p, flags).has_value());
  }
  EXPECT_EQ(gaps.last().blocks, 0);
}

TEST(DriftMonitorTest, BlockLengthFollowsTheSamplePeriod) {
  // 10 Hz: the same stream in time alarms at the same time.
  DriftMonitor slow(1.0);
  DriftMonitor fast(0.1);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal;
  double slow_s = -1.0;
  double fast_s = -1.0;
  for (int n = 0; n < 36000; ++n) {
    const double t = 0.1 * n;
    const double p = (static_cast<int>(t) / 300) % 2 == 1 ? 0.05 : 0.0;
    const double c = 0.4 * p + 0.005 * normal(rng);
    if (auto e = fast.Add(t, c, p, 0u); e && fast_s < 0) fast_s = t;
    if (n % 10 == 0) {
      if (auto e = slow.Add(t, c, p, 0u); e && slow_s < 0) slow_s = t;
    }
  }
  ASSERT_GT(slow_s, 0.0);
  ASSERT_GT(fast_s, 0.0);
  EXPECT_NEAR(fast_s, slow_s, 61.0);
}

}  // namespace
}  // namespace gyrocomp
