#include "sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::sim {
namespace {

using ::gyrocomp::testing::IsOk;
using ::gyrocomp::testing::StatusIs;
using ::testing::HasSubstr;

const char* const kSerials[] = {"4FLG-0001", "4FLG-0002", "4FLG-0003"};
constexpr Scenario kScenarios[] = {Scenario::kStartup, Scenario::kModeHop, Scenario::kCurrentStep};

double Mean(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double Std(const std::vector<double>& v) {
  const double m = Mean(v);
  double s = 0.0;
  for (const double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

// Bias with the (known) glitch samples replaced by their neighbours' mean:
// the paper's std is of the deglitched bias.
std::vector<double> DeglitchedBias(const SimulatedRecord& sim) {
  std::vector<double> b = sim.record.bias_hz;
  for (const std::size_t i : sim.truth.bias_glitch_indices) {
    b[i] = 0.5 * (b[i - 1] + b[i + 1]);
  }
  return b;
}

SimulatedRecord MustSimulate(const std::string& serial, Scenario scenario, std::uint64_t seed,
                             const SimOptions& o = {}) {
  absl::StatusOr<SimulatedRecord> r = Simulate(serial, scenario, seed, o);
  EXPECT_TRUE(r.ok()) << r.status();
  return r.ok() ? *std::move(r) : SimulatedRecord{};
}

TEST(SimulateTest, IsDeterministic) {
  for (const Scenario sc : kScenarios) {
    const SimulatedRecord a = MustSimulate("4FLG-0001", sc, 7);
    const SimulatedRecord b = MustSimulate("4FLG-0001", sc, 7);
    EXPECT_EQ(a.record.name, b.record.name);
    EXPECT_EQ(a.record.t_s, b.record.t_s);
    EXPECT_EQ(a.record.bias_hz, b.record.bias_hz);
    EXPECT_EQ(a.record.intensity_v, b.record.intensity_v);
    EXPECT_EQ(a.record.temperature_c, b.record.temperature_c);
    EXPECT_EQ(a.record.current_ma, b.record.current_ma);
    EXPECT_EQ(a.truth.drift_hz, b.truth.drift_hz);
    EXPECT_EQ(a.truth.bias_glitch_indices, b.truth.bias_glitch_indices);
  }
}

TEST(SimulateTest, DifferentSerialsDiffer) {
  const SimulatedRecord a = MustSimulate("4FLG-0001", Scenario::kStartup, 1);
  const SimulatedRecord b = MustSimulate("4FLG-0002", Scenario::kStartup, 1);
  EXPECT_NE(a.truth.drift_hz, b.truth.drift_hz);
  EXPECT_NE(a.record.intensity_v, b.record.intensity_v);
  EXPECT_NE(a.truth.white_noise_hz, b.truth.white_noise_hz);
}

// A new seed is a fresh record of the same gyro: new noise and events, the
// same physics (the noise-free start-up differs only through the air
// temperature, by far less than the drift itself).
TEST(SimulateTest, DifferentSeedsAreFreshRecordsOfTheSameGyro) {
  const SimulatedRecord a = MustSimulate("4FLG-0001", Scenario::kModeHop, 1);
  const SimulatedRecord b = MustSimulate("4FLG-0001", Scenario::kModeHop, 2);
  EXPECT_NE(a.record.bias_hz, b.record.bias_hz);
  EXPECT_NE(a.truth.white_noise_hz, b.truth.white_noise_hz);
  EXPECT_NE(a.truth.event_indices, b.truth.event_indices);

  SimOptions quiet;
  quiet.noise_scale = 0.0;
  quiet.glitch_rate_per_sample = 0.0;
  const SimulatedRecord c = MustSimulate("4FLG-0001", Scenario::kStartup, 1, quiet);
  const SimulatedRecord d = MustSimulate("4FLG-0001", Scenario::kStartup, 2, quiet);
  double max_diff = 0.0;
  for (std::size_t i = 0; i < c.truth.drift_hz.size(); ++i) {
    max_diff = std::max(max_diff, std::fabs(c.truth.drift_hz[i] - d.truth.drift_hz[i]));
  }
  EXPECT_GT(max_diff, 0.0);
  EXPECT_LT(max_diff, 0.5 * Std(c.truth.drift_hz));
}

TEST(SimulateTest, RecordShapeTimesAndFiniteness) {
  for (const Scenario sc : kScenarios) {
    const SimulatedRecord s = MustSimulate("4FLG-0002", sc, 3);
    const Record& r = s.record;
    const std::size_t n = static_cast<std::size_t>(ScenarioDefaultDurationS(sc));
    ASSERT_EQ(r.size(), n);
    for (const auto* v : {&r.bias_hz, &r.intensity_v, &r.temperature_c, &r.current_ma,
                          &s.truth.drift_hz, &s.truth.random_walk_hz, &s.truth.white_noise_hz,
                          &s.truth.intensity_true_v, &s.truth.block_temperature_c}) {
      ASSERT_EQ(v->size(), n);
      for (const double x : *v) ASSERT_TRUE(std::isfinite(x));
    }
    ASSERT_EQ(s.truth.mode.size(), n);
    EXPECT_EQ(r.t_s.front(), ScenarioStartS(sc));
    for (std::size_t i = 1; i < n; ++i) ASSERT_GT(r.t_s[i], r.t_s[i - 1]);
    EXPECT_THAT(r.name, HasSubstr("4FLG-0002"));
    EXPECT_THAT(r.name, HasSubstr(std::string(ScenarioName(sc))));
  }
}

TEST(SimulateTest, BiasIsQuantisedToTheResolution) {
  const SimulatedRecord s = MustSimulate("4FLG-0001", Scenario::kModeHop, 4);
  for (const double b : s.record.bias_hz) {
    const double steps = b / 1e-4;
    ASSERT_NEAR(steps, std::round(steps), 1e-6);
  }
}

// drift + walk + white is the bias to within half a quantum, except where a
// bias glitch was added.
TEST(SimulateTest, TruthComponentsSumToTheBias) {
  for (const Scenario sc : kScenarios) {
    SimOptions o;
    o.glitch_rate_per_sample = 0.005;
    const SimulatedRecord s = MustSimulate("4FLG-0003", sc, 5, o);
    const GroundTruth& t = s.truth;
    ASSERT_FALSE(t.bias_glitch_indices.empty());
    for (std::size_t i = 0; i < s.record.size(); ++i) {
      if (std::binary_search(t.bias_glitch_indices.begin(), t.bias_glitch_indices.end(), i)) {
        continue;
      }
      ASSERT_NEAR(s.record.bias_hz[i], t.drift_hz[i] + t.random_walk_hz[i] + t.white_noise_hz[i],
                  0.5e-4 + 1e-12)
          << "sample " << i;
    }
    EXPECT_EQ(t.random_walk_hz[0], 0.0);
  }
}

TEST(SimulateTest, GlitchesAreIsolatedSpikesAtTheTruthIndices) {
  SimOptions o;
  o.glitch_rate_per_sample = 0.005;
  const SimulatedRecord s = MustSimulate("4FLG-0001", Scenario::kCurrentStep, 6, o);
  const GroundTruth& t = s.truth;
  ASSERT_GE(t.bias_glitch_indices.size(), 3u);
  ASSERT_GE(t.intensity_glitch_indices.size(), 3u);
  const double i0 = ParamsForSerial("4FLG-0001").intensity_nominal_v;
  for (const std::size_t i : t.bias_glitch_indices) {
    const double excess =
        s.record.bias_hz[i] - (t.drift_hz[i] + t.random_walk_hz[i] + t.white_noise_hz[i]);
    EXPECT_GE(std::fabs(excess), 0.15 - 1e-4);
    EXPECT_LE(std::fabs(excess), 0.6 + 1e-4);
  }
  for (const std::size_t i : t.intensity_glitch_indices) {
    const double excess = s.record.intensity_v[i] - t.intensity_true_v[i];
    EXPECT_GE(std::fabs(excess), 0.003 * i0 - 1e-4);
    EXPECT_LE(std::fabs(excess), 0.02 * i0 + 1e-4);
  }
  // Every intensity sample off the glitch list is within 6 read-noise sigma.
  const double read_v = ParamsForSerial("4FLG-0001").intensity_read_noise_v;
  for (std::size_t i = 0; i < s.record.size(); ++i) {
    if (std::binary_search(t.intensity_glitch_indices.begin(), t.intensity_glitch_indices.end(),
                           i)) {
      continue;
    }
    ASSERT_LT(std::fabs(s.record.intensity_v[i] - t.intensity_true_v[i]), 6.0 * read_v);
  }
  // Isolated: at least 20 samples between glitch events.
  std::vector<std::size_t> all = t.bias_glitch_indices;
  all.insert(all.end(), t.intensity_glitch_indices.begin(), t.intensity_glitch_indices.end());
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  for (std::size_t k = 1; k < all.size(); ++k) EXPECT_GE(all[k] - all[k - 1], 20u);
}

TEST(SimulateTest, DefaultGlitchRateIsAboutOneIn2000) {
  std::size_t events = 0, samples = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const SimulatedRecord s = MustSimulate("4FLG-0002", Scenario::kModeHop, seed);
    std::vector<std::size_t> all = s.truth.bias_glitch_indices;
    all.insert(all.end(), s.truth.intensity_glitch_indices.begin(),
               s.truth.intensity_glitch_indices.end());
    std::sort(all.begin(), all.end());
    events += std::unique(all.begin(), all.end()) - all.begin();
    samples += s.record.size();
  }
  // Expected 18 events in 36000 samples; Poisson 99.9 % range ~[6, 33].
  EXPECT_GE(events, 6u);
  EXPECT_LE(events, 33u);
  EXPECT_GT(samples, 0u);
}

TEST(SimulateTest, ZeroGlitchRateAndNoiseGiveTheCleanDrift) {
  SimOptions o;
  o.glitch_rate_per_sample = 0.0;
  o.noise_scale = 0.0;
  o.bias_resolution_hz = 0.0;
  const SimulatedRecord s = MustSimulate("4FLG-0001", Scenario::kStartup, 8, o);
  EXPECT_TRUE(s.truth.bias_glitch_indices.empty());
  EXPECT_TRUE(s.truth.intensity_glitch_indices.empty());
  EXPECT_EQ(s.record.bias_hz, s.truth.drift_hz);
  EXPECT_EQ(s.record.intensity_v, s.truth.intensity_true_v);
}

// The deglitched bias std is within a factor 2 of the paper's "before"
// values (0.0977, 0.0403, 0.2947 Hz) for each of three gyros (mean of two
// records each).
TEST(SimulateTest, StdBeforeIsNearThePapersValues) {
  const double paper_hz[] = {0.0977, 0.0403, 0.2947};
  for (int k = 0; k < 3; ++k) {
    for (const char* serial : kSerials) {
      double mean_std = 0.0;
      for (std::uint64_t seed = 1; seed <= 2; ++seed) {
        mean_std += 0.5 * Std(DeglitchedBias(MustSimulate(serial, kScenarios[k], seed)));
      }
      SCOPED_TRACE(std::string(serial) + " " + std::string(ScenarioName(kScenarios[k])));
      EXPECT_GT(mean_std, 0.5 * paper_hz[k]);
      EXPECT_LT(mean_std, 2.0 * paper_hz[k]);
    }
  }
}

TEST(SimulateTest, IntensityExplainedDriftDominatesTheUnexplainedPart) {
  for (const Scenario sc : kScenarios) {
    for (const char* serial : kSerials) {
      const SimulatedRecord s = MustSimulate(serial, sc, 9);
      std::vector<double> unexplained(s.record.size());
      for (std::size_t i = 0; i < unexplained.size(); ++i) {
        unexplained[i] = s.truth.random_walk_hz[i] + s.truth.white_noise_hz[i];
      }
      SCOPED_TRACE(std::string(serial) + " " + std::string(ScenarioName(sc)));
      EXPECT_GT(Std(s.truth.drift_hz), 3.0 * Std(unexplained));
      // The residual floor is about 0.01 Hz on 1 s samples.
      EXPECT_GT(Std(unexplained), 0.004);
      EXPECT_LT(Std(unexplained), 0.012);
    }
  }
}

// Hops are visible as steps of at least 0.3 % of I0 in the measured
// intensity (after a 5-point median removes isolated glitches), exactly at
// the truth's event indices.
TEST(SimulateTest, ModeHopsAreVisibleInIntensity) {
  for (const int hops : {3, 4, 5}) {
    SimOptions o;
    o.mode_hops = hops;
    const SimulatedRecord s = MustSimulate("4FLG-0002", Scenario::kModeHop, 10 + hops, o);
    const std::vector<double>& in = s.record.intensity_v;
    std::vector<double> med(in.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
      const std::size_t lo = i < 2 ? 0 : i - 2;
      const std::size_t hi = std::min(in.size() - 1, i + 2);
      std::vector<double> w(in.begin() + lo, in.begin() + hi + 1);
      std::nth_element(w.begin(), w.begin() + w.size() / 2, w.end());
      med[i] = w[w.size() / 2];
    }
    const double i0 = ParamsForSerial("4FLG-0002").intensity_nominal_v;
    std::vector<std::size_t> steps;
    for (std::size_t i = 1; i < med.size(); ++i) {
      if (std::fabs(med[i] - med[i - 1]) > 0.0015 * i0) steps.push_back(i);
    }
    EXPECT_EQ(steps, s.truth.event_indices) << hops << " hops";
    ASSERT_EQ(s.truth.event_indices.size(), static_cast<std::size_t>(hops));
    // The mode changes at every event and only there.
    for (const std::size_t e : s.truth.event_indices) {
      EXPECT_NE(s.truth.mode[e], s.truth.mode[e - 1]);
    }
  }
}

TEST(SimulateTest, DefaultEventCountsAreDrawnFromTheSeed) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const std::size_t hops =
        MustSimulate("4FLG-0001", Scenario::kModeHop, seed).truth.event_indices.size();
    EXPECT_GE(hops, 3u);
    EXPECT_LE(hops, 5u);
    const std::size_t steps =
        MustSimulate("4FLG-0001", Scenario::kCurrentStep, seed).truth.event_indices.size();
    EXPECT_GE(steps, 4u);
    EXPECT_LE(steps, 6u);
  }
  EXPECT_TRUE(MustSimulate("4FLG-0001", Scenario::kStartup, 1).truth.event_indices.empty());
}

// Current steps show in current_ma; intensity follows them with the lag and
// the block temperature follows slowly.
TEST(SimulateTest, CurrentStepsDriveIntensityAndTemperature) {
  SimOptions o;
  o.current_steps = 4;
  const SimulatedRecord s = MustSimulate("4FLG-0003", Scenario::kCurrentStep, 11, o);
  const GyroParams p = ParamsForSerial("4FLG-0003");
  ASSERT_EQ(s.truth.event_indices.size(), 4u);
  for (const std::size_t e : s.truth.event_indices) {
    const double di_ma = s.record.current_ma[e + 1] - s.record.current_ma[e - 1];
    EXPECT_GE(std::fabs(di_ma), 0.099);
    // 60 s later the intensity has moved in the current's direction.
    const double dv = s.truth.intensity_true_v[e + 60] - s.truth.intensity_true_v[e - 1];
    EXPECT_GT(dv * di_ma, 0.0);
    EXPECT_GT(std::fabs(dv), 0.5 * p.intensity_per_ma * std::fabs(di_ma) * p.intensity_nominal_v);
    // The block warms when the current goes up, cools when it goes down.
    const double dt_c = s.truth.block_temperature_c[e + 100] - s.truth.block_temperature_c[e - 1];
    EXPECT_GT(dt_c * di_ma, 0.0);
  }
  EXPECT_NEAR(Mean(s.record.temperature_c), Mean(s.truth.block_temperature_c), 0.01);
}

TEST(SimulateTest, SamplePeriodSetsSpacingAndNoiseScalesWithIt) {
  SimOptions o;
  o.sample_period_s = 0.1;
  o.duration_s = 300.0;
  const SimulatedRecord fast = MustSimulate("4FLG-0001", Scenario::kStartup, 12, o);
  ASSERT_EQ(fast.record.size(), 3000u);
  EXPECT_NEAR(fast.record.t_s[1] - fast.record.t_s[0], 0.1, 1e-12);
  const double sigma = ParamsForSerial("4FLG-0001").white_noise_hz;
  // White frequency noise: per-sample std sigma / sqrt(dt).
  EXPECT_NEAR(Std(fast.truth.white_noise_hz), sigma / std::sqrt(0.1),
              0.05 * sigma / std::sqrt(0.1));
}

TEST(SimulateTest, RejectsBadSerials) {
  EXPECT_THAT(Simulate("", Scenario::kStartup, 1),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("empty")));
  EXPECT_THAT(Simulate(std::string(129, 'x'), Scenario::kStartup, 1),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("129")));
  EXPECT_THAT(Simulate("bad\nserial", Scenario::kStartup, 1),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("non-printable")));
  GyroParams p = ParamsForSerial("x");
  p.serial = "";
  EXPECT_THAT(SimulateGyro(p, Scenario::kStartup, 1), StatusIs(absl::StatusCode::kInvalidArgument));
}

TEST(SimulateTest, RejectsBadOptions) {
  auto with = [](auto set) {
    SimOptions o;
    set(o);
    return o;
  };
  const struct {
    Scenario scenario;
    SimOptions options;
    const char* message;
  } cases[] = {
      {Scenario::kStartup, with([](SimOptions& o) { o.duration_s = 0.0; }), "duration_s"},
      {Scenario::kStartup, with([](SimOptions& o) { o.duration_s = -5.0; }), "duration_s"},
      {Scenario::kStartup, with([](SimOptions& o) { o.duration_s = NAN; }), "duration_s"},
      {Scenario::kStartup, with([](SimOptions& o) { o.duration_s = 20.0; }), "samples"},
      {Scenario::kStartup, with([](SimOptions& o) { o.duration_s = 1e9; }), "samples"},
      {Scenario::kStartup, with([](SimOptions& o) { o.sample_period_s = 0.0; }), "sample_period_s"},
      {Scenario::kStartup, with([](SimOptions& o) { o.sample_period_s = 11.0; }),
       "sample_period_s"},
      {Scenario::kStartup, with([](SimOptions& o) { o.glitch_rate_per_sample = 0.5; }),
       "glitch_rate"},
      {Scenario::kStartup, with([](SimOptions& o) { o.noise_scale = -1.0; }), "noise_scale"},
      {Scenario::kStartup, with([](SimOptions& o) { o.bias_resolution_hz = -1e-4; }),
       "bias_resolution_hz"},
      {Scenario::kStartup, with([](SimOptions& o) { o.mode_hops = 3; }), "mode_hops"},
      {Scenario::kModeHop, with([](SimOptions& o) { o.current_steps = 3; }), "current_steps"},
      {Scenario::kModeHop, with([](SimOptions& o) { o.mode_hops = -1; }), "mode_hops"},
      {Scenario::kModeHop, with([](SimOptions& o) { o.mode_hops = 21; }), "mode_hops"},
      {Scenario::kModeHop, with([](SimOptions& o) {
         o.mode_hops = 5;
         o.duration_s = 600.0;
       }),
       "at least 840"},
      {Scenario::kCurrentStep, with([](SimOptions& o) {
         o.current_steps = 2;
         o.duration_s = 400.0;
       }),
       "at least 480"},
  };
  for (const auto& c : cases) {
    EXPECT_THAT(Simulate("4FLG-0001", c.scenario, 1, c.options),
                StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr(c.message)))
        << c.message;
  }
  // The boundary cases are accepted.
  EXPECT_THAT(Simulate("4FLG-0001", Scenario::kModeHop, 1, with([](SimOptions& o) {
                         o.mode_hops = 5;
                         o.duration_s = 840.0;
                       })),
              IsOk());
  EXPECT_THAT(
      Simulate("4FLG-0001", Scenario::kModeHop, 1, with([](SimOptions& o) { o.mode_hops = 0; })),
      IsOk());
  EXPECT_THAT(Simulate("4FLG-0001", Scenario::kStartup, 1,
                       with([](SimOptions& o) { o.duration_s = 32.0; })),
              IsOk());
}

}  // namespace
}  // namespace gyrocomp::sim
