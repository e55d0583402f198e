#include "core/data/hop_filter.h"

#include <cmath>
#include <cstring>
#include <vector>

#include "core/data/features.h"
#include "gtest/gtest.h"

namespace gyrocomp {
namespace {

bool BitEqual(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Every decided sample of `intensity`, with the Push call (sample index)
// that emitted it.
struct Decided {
  HopSample sample;
  long emitted_at;
};

std::vector<Decided> Feed(HopFilter& filter, const std::vector<double>& intensity) {
  std::vector<Decided> out;
  HopSample s[2];
  for (std::size_t t = 0; t < intensity.size(); ++t) {
    const int n = filter.Push(intensity[t], s);
    for (int k = 0; k < n; ++k) out.push_back({s[k], static_cast<long>(t)});
  }
  return out;
}

// A slow ramp with a little ripple: no step is a hop.
std::vector<double> Ramp(int n) {
  std::vector<double> v;
  for (int t = 0; t < n; ++t) v.push_back(0.3 + 1e-4 * t + 1e-6 * std::sin(0.7 * t));
  return v;
}

TEST(HopFilterTest, DefaultRuleGivesTheFeaturesOfMakeFeaturesBitForBit) {
  Record r;
  const std::vector<double> i = Ramp(200);
  for (std::size_t t = 0; t < i.size(); ++t) {
    r.t_s.push_back(static_cast<double>(t));
    r.bias_hz.push_back(0.0);
    r.intensity_v.push_back(i[t]);
  }
  const Normaliser unit{0.0, 1.0, 0.0, 1.0};
  const FeatureSet f = MakeFeatures({r}, unit);
  HopFilter filter;
  const std::vector<Decided> d = Feed(filter, i);
  ASSERT_EQ(static_cast<int>(d.size()), f.num_samples());
  for (std::size_t k = 0; k < d.size(); ++k) {
    EXPECT_EQ(d[k].sample.index, static_cast<long>(k) + kFirstFeatureSample);
    EXPECT_EQ(d[k].emitted_at, d[k].sample.index);
    EXPECT_TRUE(BitEqual(d[k].sample.u, f.x[3 * k]));
    EXPECT_TRUE(BitEqual(d[k].sample.du, f.x[3 * k + 1]));
    EXPECT_TRUE(BitEqual(d[k].sample.d2u, f.x[3 * k + 2]));
    EXPECT_EQ(d[k].sample.h, 0.0);
  }
}

TEST(HopFilterTest, SettledStepIsAHopDecidedOneSampleLate) {
  std::vector<double> i = Ramp(100);
  for (std::size_t t = 50; t < i.size(); ++t) i[t] += 0.01;  // hop at sample 50
  HopFilter filter({0.003, 0.3});
  const std::vector<Decided> d = Feed(filter, i);
  ASSERT_EQ(d.size(), i.size() - 2);  // every sample decided, none lost
  for (const Decided& x : d) {
    const long t = x.sample.index;
    EXPECT_EQ(x.emitted_at, t == 50 ? 51 : t) << t;
    // The hop step holds the ramp's step of that sample too, so the hop
    // state and the de-hopped intensity are off by about one ramp step.
    EXPECT_NEAR(x.sample.h, t >= 50 ? 0.01 : 0.0, 2e-4) << t;
    if (t < 50) {
      EXPECT_EQ(x.sample.h, 0.0);
    }
    EXPECT_NEAR(x.sample.u, 0.3 + 1e-4 * static_cast<double>(t), 2e-4) << t;
    EXPECT_LT(std::fabs(x.sample.du), 2e-4) << t;
  }
  EXPECT_NEAR(filter.hop_state(), 0.01, 2e-4);
}

TEST(HopFilterTest, LaggedStepIsNotAHop) {
  // A discharge-current step: the intensity follows with a 5 s lag, so the
  // step after the first is 0.82 of it.
  std::vector<double> i = Ramp(100);
  for (std::size_t t = 50; t < i.size(); ++t) {
    i[t] += 0.02 * (1.0 - std::exp(-static_cast<double>(t - 49) / 5.0));
  }
  HopFilter filter({0.003, 0.3});
  const std::vector<Decided> d = Feed(filter, i);
  ASSERT_EQ(d.size(), i.size() - 2);
  for (const Decided& x : d) EXPECT_EQ(x.sample.h, 0.0) << x.sample.index;
  // Candidates (the first steps of at least the threshold) were decided late.
  EXPECT_EQ(d[50 - kFirstFeatureSample].emitted_at, 51);
}

TEST(HopFilterTest, GlitchAndItsReturnAreNotHops) {
  std::vector<double> i = Ramp(100);
  i[40] += 0.05;  // a one-sample handling glitch
  HopFilter filter({0.003, 0.3});
  const std::vector<Decided> d = Feed(filter, i);
  ASSERT_EQ(d.size(), i.size() - 2);
  for (const Decided& x : d) EXPECT_EQ(x.sample.h, 0.0) << x.sample.index;
}

TEST(HopFilterTest, HopThatReturnsRestoresTheStartState) {
  std::vector<double> i = Ramp(200);
  for (std::size_t t = 60; t < 120; ++t) i[t] -= 0.004;
  HopFilter filter({0.002, 0.3});
  const std::vector<Decided> d = Feed(filter, i);
  for (const Decided& x : d) {
    const long t = x.sample.index;
    EXPECT_NEAR(x.sample.h, t >= 60 && t < 120 ? -0.004 : 0.0, 3e-4) << t;
    if (t < 60) {
      EXPECT_EQ(x.sample.h, 0.0);
    }
  }
}

TEST(HopFilterTest, CandidateAtTheLastSampleIsNeverEmittedAndResetForgets) {
  std::vector<double> i = Ramp(20);
  i.back() += 0.01;
  HopFilter filter({0.003, 0.3});
  const std::vector<Decided> d = Feed(filter, i);
  EXPECT_EQ(d.size(), i.size() - 3);
  filter.Reset();
  EXPECT_EQ(filter.samples(), 0);
  const std::vector<Decided> again = Feed(filter, Ramp(20));
  EXPECT_EQ(again.size(), 18u);
  EXPECT_EQ(again.front().sample.index, kFirstFeatureSample);
}

TEST(HopFilterTest, DefaultRuleIsDisabled) {
  EXPECT_FALSE(HopRule{}.enabled());
  EXPECT_TRUE((HopRule{0.01, 0.3}).enabled());
}

}  // namespace
}  // namespace gyrocomp
