#include <cmath>
#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "gtest/gtest.h"
#include "sim/gyro_params.h"
#include "sim/known_law.h"
#include "sim/profile.h"
#include "sim/simulator.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::sim {
namespace {

using ::gyrocomp::testing::StatusIs;

SimOptions Hard() {
  SimOptions o;
  o.profile = SimProfile::kHard;
  return o;
}

SimulatedRecord MustSimulate(const std::string& serial, Scenario scenario, std::uint64_t seed,
                             const SimOptions& o) {
  absl::StatusOr<SimulatedRecord> r = Simulate(serial, scenario, seed, o);
  EXPECT_TRUE(r.ok()) << r.status();
  return r.ok() ? *std::move(r) : SimulatedRecord{};
}

double Std(const std::vector<double>& v) {
  double mean = 0.0;
  for (const double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double s = 0.0;
  for (const double x : v) s += (x - mean) * (x - mean);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

TEST(SimProfileTest, ParsesBothNames) {
  EXPECT_EQ(*ParseSimProfile("easy"), SimProfile::kEasy);
  EXPECT_EQ(*ParseSimProfile("hard"), SimProfile::kHard);
  EXPECT_EQ(SimProfileName(SimProfile::kHard), "hard");
  EXPECT_THAT(ParseSimProfile("Hard"), StatusIs(absl::StatusCode::kInvalidArgument));
}

// The hard gyro is the easy one plus hard-only fields: no easy draw moved.
TEST(HardProfileTest, KeepsEveryEasyParameter) {
  const GyroParams easy = ParamsForSerial("DILAG-2001");
  const GyroParams hard = ParamsForSerial("DILAG-2001", SimProfile::kHard);
  EXPECT_EQ(easy.lamb_hz, hard.lamb_hz);
  EXPECT_EQ(easy.lamb2_hz, hard.lamb2_hz);
  EXPECT_EQ(easy.random_walk_hz_per_sqrt_s, hard.random_walk_hz_per_sqrt_s);
  for (int m = 0; m < kNumModes; ++m) {
    EXPECT_EQ(easy.modes[m].bias_offset_hz, hard.modes[m].bias_offset_hz);
    EXPECT_EQ(easy.modes[m].lamb_hz, hard.modes[m].lamb_hz);
    EXPECT_EQ(easy.modes[m].extra_curvature_hz, 0.0);
  }
  EXPECT_EQ(easy.monitor_tempco_per_k, 0.0);
  EXPECT_EQ(easy.flicker_pole_std_hz, 0.0);
  const double tempco = std::fabs(hard.monitor_tempco_per_k);
  EXPECT_GE(tempco, 50e-6);
  EXPECT_LE(tempco, 300e-6);
  EXPECT_EQ(hard.hop_size_spread, 0.3);
  EXPECT_NE(hard.modes[1].extra_curvature_hz, 0.0);
}

TEST(HardProfileTest, BiasIsTheSumOfItsParts) {
  for (const Scenario sc : {Scenario::kStartup, Scenario::kModeHop, Scenario::kCurrentStep}) {
    const SimulatedRecord s = MustSimulate("DILAG-2002", sc, 4, Hard());
    const std::set<std::size_t> glitches(s.truth.bias_glitch_indices.begin(),
                                         s.truth.bias_glitch_indices.end());
    ASSERT_EQ(s.truth.flicker_hz.size(), s.record.size());
    ASSERT_EQ(s.truth.mode.size(), s.record.size());
    for (std::size_t i = 0; i < s.record.size(); ++i) {
      if (glitches.count(i) != 0) continue;
      const double parts = s.truth.drift_hz[i] + s.truth.random_walk_hz[i] + s.truth.flicker_hz[i] +
                           s.truth.white_noise_hz[i];
      ASSERT_LE(std::fabs(s.record.bias_hz[i] - parts), 0.5e-4 + 1e-12) << i;
    }
  }
}

TEST(HardProfileTest, FlickerIsSizedToThePapersResidual) {
  double sum = 0.0;
  int count = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const SimulatedRecord s = MustSimulate("DILAG-2003", Scenario::kModeHop, seed, Hard());
    sum += Std(s.truth.flicker_hz);
    ++count;
  }
  // docs/SIMULATOR.md: about 0.011 Hz within an hour.
  EXPECT_GT(sum / count, 0.006);
  EXPECT_LT(sum / count, 0.018);
}

TEST(HardProfileTest, GapsRemoveSamplesAndKeepTruthAligned) {
  std::size_t gaps = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const SimulatedRecord s = MustSimulate("DILAG-2004", Scenario::kCurrentStep, seed, Hard());
    gaps += s.truth.gaps;
    std::size_t jumps = 0;
    for (std::size_t i = 1; i < s.record.size(); ++i) {
      ASSERT_GT(s.record.t_s[i], s.record.t_s[i - 1]);
      if (s.record.t_s[i] - s.record.t_s[i - 1] > 1.5) ++jumps;
    }
    EXPECT_EQ(jumps, s.truth.gaps);
    EXPECT_EQ(s.record.size() + s.truth.missing_samples, 3600u);
    EXPECT_EQ(s.truth.drift_hz.size(), s.record.size());
    EXPECT_EQ(s.truth.hop_scale.size(), s.record.size());
  }
  EXPECT_GT(gaps, 0u);
}

TEST(HardProfileTest, MonitorDriftsAndSticks) {
  std::size_t stuck = 0;
  std::set<double> rates;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const SimulatedRecord s = MustSimulate("DILAG-2005", Scenario::kModeHop, seed, Hard());
    const double rate = std::fabs(s.truth.monitor_gain_drift_per_h);
    EXPECT_GE(rate, 0.0005);
    EXPECT_LE(rate, 0.002);
    rates.insert(s.truth.monitor_gain_drift_per_h);
    stuck += s.truth.intensity_stuck_indices.size();
    for (const std::size_t i : s.truth.intensity_stuck_indices) {
      ASSERT_GT(i, 0u);
      // A stuck sample repeats the last converted value (unless a gap
      // removed it).
      if (s.record.t_s[i] - s.record.t_s[i - 1] < 1.5) {
        EXPECT_EQ(s.record.intensity_v[i], s.record.intensity_v[i - 1]);
      }
    }
  }
  EXPECT_EQ(rates.size(), 8u);  // differs between records
  EXPECT_GT(stuck, 0u);
}

TEST(HardProfileTest, ModeHopsStartAnywhereAndVaryInSize) {
  int neighbour_starts = 0;
  std::set<double> scales;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const SimulatedRecord s = MustSimulate("DILAG-2006", Scenario::kModeHop, seed, Hard());
    if (s.truth.mode.front() != 0) ++neighbour_starts;
    for (std::size_t i = 0; i < s.truth.mode.size(); ++i) {
      if (s.truth.mode[i] == 0) {
        EXPECT_EQ(s.truth.hop_scale[i], 1.0);
      } else {
        EXPECT_GE(s.truth.hop_scale[i], 0.7);
        EXPECT_LE(s.truth.hop_scale[i], 1.3);
        scales.insert(s.truth.hop_scale[i]);
      }
    }
  }
  EXPECT_GT(neighbour_starts, 1);
  EXPECT_LT(neighbour_starts, 11);
  EXPECT_GT(scales.size(), 10u);
}

TEST(HardProfileTest, StartUpsSpanTheChamberRange) {
  double coldest = 100.0, hottest = -100.0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const SimulatedRecord s = MustSimulate("DILAG-2007", Scenario::kStartup, seed, Hard());
    coldest = std::min(coldest, s.truth.block_temperature_c.front());
    hottest = std::max(hottest, s.truth.block_temperature_c.front());
  }
  EXPECT_LT(coldest, 5.0);
  EXPECT_GT(hottest, 30.0);
  EXPECT_GE(coldest, -21.0);
  EXPECT_LE(hottest, 51.0);

  SimOptions o = Hard();
  o.startup_ambient_c = std::make_pair(40.0, 41.0);
  const SimulatedRecord hot = MustSimulate("DILAG-2007", Scenario::kStartup, 3, o);
  EXPECT_GT(hot.truth.block_temperature_c.front(), 39.0);
  EXPECT_LT(hot.truth.block_temperature_c.front(), 42.0);
}

TEST(HardProfileTest, RejectsAStartupRangeWhereItDoesNotApply) {
  SimOptions o;
  o.startup_ambient_c = std::make_pair(0.0, 10.0);
  EXPECT_THAT(Simulate("DILAG-2008", Scenario::kStartup, 1, o),
              StatusIs(absl::StatusCode::kInvalidArgument));
  o.profile = SimProfile::kHard;
  EXPECT_THAT(Simulate("DILAG-2008", Scenario::kModeHop, 1, o),
              StatusIs(absl::StatusCode::kInvalidArgument));
  o.startup_ambient_c = std::make_pair(10.0, 0.0);
  EXPECT_THAT(Simulate("DILAG-2008", Scenario::kStartup, 1, o),
              StatusIs(absl::StatusCode::kInvalidArgument));
}

// The law at the true intensity is the true drift, except on the first
// sample of a hop (a mix of two modes over its gate).
TEST(KnownLawTest, ReproducesTheTrueDriftAtTheTrueIntensity) {
  for (const SimProfile profile : {SimProfile::kEasy, SimProfile::kHard}) {
    SimOptions o;
    o.profile = profile;
    const SimulatedRecord s = MustSimulate("DILAG-2009", Scenario::kModeHop, 2, o);
    const GyroParams params = ParamsForSerial("DILAG-2009", profile);
    const std::vector<double> law = KnownLawDrift(params, s.truth, s.truth.intensity_true_v);
    const std::set<std::size_t> hops(s.truth.event_indices.begin(), s.truth.event_indices.end());
    for (std::size_t i = 0; i < law.size(); ++i) {
      if (profile == SimProfile::kHard && hops.count(i) != 0) continue;
      ASSERT_NEAR(law[i], s.truth.drift_hz[i], 1e-9) << SimProfileName(profile) << " " << i;
    }
  }
}

}  // namespace
}  // namespace gyrocomp::sim
