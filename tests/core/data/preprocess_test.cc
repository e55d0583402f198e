#include "core/data/preprocess.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::StatusIs;
using ::testing::DoubleEq;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::vector<double> Noisy(int n, double drift_per_sample, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = 5.0 + drift_per_sample * i + noise(rng);
  return v;
}

TEST(HampelFilterTest, ReplacesInjectedSpikesWithWindowMedian) {
  std::vector<double> values = Noisy(400, 1e-4, 1);
  const std::vector<double> clean = values;
  const int spikes[] = {0, 57, 58, 200, 399};  // both ends and a double spike
  for (int i : spikes) values[i] += (i % 2 == 0 ? 1.0 : -1.0);
  const PreprocessOptions defaults;
  EXPECT_EQ(HampelFilter(values, defaults.hampel_half_window, defaults.hampel_threshold), 5);
  for (int i = 0; i < 400; ++i) {
    if (i == 0 || i == 57 || i == 58 || i == 200 || i == 399) {
      EXPECT_NEAR(values[i], clean[i], 0.05) << i;  // near the true value
      EXPECT_NE(values[i], clean[i]) << i;          // it is the median
    } else {
      EXPECT_EQ(values[i], clean[i]) << i;  // untouched, bit for bit
    }
  }
}

TEST(HampelFilterTest, LeavesCleanDataUntouched) {
  const PreprocessOptions defaults;
  const int h = defaults.hampel_half_window;
  const double k = defaults.hampel_threshold;
  // Smooth signals: ramp, curved drift, slow sine.
  std::vector<double> smooth(3000);
  for (int i = 0; i < 3000; ++i) {
    smooth[i] = 0.3 + 1e-4 * i - 2e-8 * i * i + 0.05 * std::sin(i / 200.0);
  }
  std::vector<double> values = smooth;
  EXPECT_EQ(HampelFilter(values, h, k), 0);
  EXPECT_EQ(values, smooth);
  // A step (mode hop) is a level change, not a glitch: kept.
  std::vector<double> step = Noisy(400, 0.0, 3);
  for (int i = 200; i < 400; ++i) step[i] += 0.5;
  const std::vector<double> step_before = step;
  EXPECT_EQ(HampelFilter(step, h, k), 0);
  EXPECT_EQ(step, step_before);
  // White noise: with the defaults at most a few in ten thousand samples are
  // replaced (each by its window median); 5 per 10000 would be 15 sigma of a
  // 0.03 % binomial rate above its expectation of 3.
  std::vector<double> noise = Noisy(20000, 0.0, 2);
  EXPECT_LE(HampelFilter(noise, h, k), 10);
}

TEST(HampelFilterTest, SmallWindowsFlagCleanNoise) {
  // Why the defaults are not the textbook 11-sample window with threshold
  // 4: on the same noise that flags ~1 % of the samples.
  std::vector<double> noise = Noisy(20000, 0.0, 2);
  EXPECT_GT(HampelFilter(noise, 5, 4.0), 100);
}

TEST(HampelFilterTest, MedianOfWindowByHand) {
  // Window at i = 2 (half window 2): {1, 2, 100, 3, 4} -> median 3,
  // MAD = median{2, 1, 97, 0, 1} = 1; |100 - 3| > 3 * 1.4826.
  std::vector<double> values = {1, 2, 100, 3, 4, 5};
  EXPECT_EQ(HampelFilter(values, 2, 3.0), 1);
  EXPECT_THAT(values, ElementsAre(1, 2, 3, 3, 4, 5));
  // Clipped window at the start with an even size: i = 0 sees {50, 1, 2}
  // (half window 2 clipped) -> median 2.
  std::vector<double> start = {50, 1, 2, 3, 4};
  EXPECT_EQ(HampelFilter(start, 2, 3.0), 1);
  EXPECT_EQ(start[0], 2.0);
  // Two samples: window {a, b}, median (a + b) / 2, MAD |a - b| / 2, so
  // |x - median| = MAD: kept for threshold 1 (MAD > 1.4826 MAD is false),
  // both replaced by the mean once threshold * 1.4826 < 1.
  std::vector<double> two = {0.0, 10.0};
  EXPECT_EQ(HampelFilter(two, 3, 1.0), 0);
  EXPECT_THAT(two, ElementsAre(0.0, 10.0));
  EXPECT_EQ(HampelFilter(two, 3, 0.5), 2);
  EXPECT_THAT(two, ElementsAre(5.0, 5.0));
}

// The definition written out directly: copy the window, sort, take medians.
int ReferenceHampel(std::vector<double>& values, int h, double threshold) {
  const std::vector<double> input = values;
  const int n = static_cast<int>(values.size());
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size();
    return m % 2 == 1 ? v[m / 2] : 0.5 * (v[m / 2 - 1] + v[m / 2]);
  };
  int replaced = 0;
  for (int i = 0; i < n; ++i) {
    std::vector<double> window(input.begin() + std::max(0, i - h),
                               input.begin() + std::min(n, i + h + 1));
    const double med = median(window);
    for (double& w : window) w = std::abs(w - med);
    const double mad = median(window);
    if (std::abs(input[i] - med) > threshold * 1.4826 * mad) {
      values[i] = med;
      ++replaced;
    }
  }
  return replaced;
}

TEST(HampelFilterTest, MatchesDefinitionBitForBit) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_int_distribution<int> level(0, 3);
  for (int h : {1, 2, 5, 15}) {
    for (double threshold : {1.0, 2.5, 5.0}) {
      // Quantised noise has many ties and windows with MAD = 0.
      std::vector<double> values(300);
      for (std::size_t i = 0; i < values.size(); ++i) {
        values[i] = i % 3 == 0 ? level(rng) * 0.25 : noise(rng);
      }
      values[17] = 40.0;
      std::vector<double> expected = values;
      const int expected_count = ReferenceHampel(expected, h, threshold);
      EXPECT_EQ(HampelFilter(values, h, threshold), expected_count);
      EXPECT_EQ(values, expected) << "h=" << h << " threshold=" << threshold;
    }
  }
  for (int n : {0, 1, 2, 3, 4}) {  // windows clipped at both ends at once
    std::vector<double> values(n);
    for (int i = 0; i < n; ++i) values[i] = noise(rng);
    std::vector<double> expected = values;
    EXPECT_EQ(HampelFilter(values, 5, 0.3), ReferenceHampel(expected, 5, 0.3));
    EXPECT_EQ(values, expected);
  }
}

TEST(BlockAverageTest, AveragesEveryChannelAndDropsPartialBlock) {
  Record r;
  r.name = "run";
  r.t_s = {0, 1, 2, 3, 4, 5, 6};
  r.bias_hz = {1, 2, 3, 4, 5, 6, 7};
  r.intensity_v = {2, 2, 2, 8, 8, 8, 100};
  r.temperature_c = {10, 11, 12, 13, 14, 15, 16};
  const Record avg = BlockAverage(r, 3);
  EXPECT_EQ(avg.name, "run");
  EXPECT_THAT(avg.t_s, ElementsAre(1.0, 4.0));
  EXPECT_THAT(avg.bias_hz, ElementsAre(2.0, 5.0));
  EXPECT_THAT(avg.intensity_v, ElementsAre(2.0, 8.0));
  EXPECT_THAT(avg.temperature_c, ElementsAre(11.0, 14.0));
  EXPECT_TRUE(avg.current_ma.empty());
  const Record same = BlockAverage(r, 1);
  EXPECT_EQ(same.bias_hz, r.bias_hz);
}

Record RampRecord(int n) {
  Record r;
  r.name = "ramp";
  for (int i = 0; i < n; ++i) {
    r.t_s.push_back(i);
    r.bias_hz.push_back(0.01 * i);
    r.intensity_v.push_back(3.0 - 0.001 * i);
  }
  return r;
}

TEST(PreprocessTest, DeglitchesBothChannels) {
  Record r = RampRecord(40);
  r.bias_hz[13] = 50.0;
  r.intensity_v[21] = -7.0;
  PreprocessReport report;
  GYRO_ASSERT_OK_AND_ASSIGN(Record out, Preprocess(r, PreprocessOptions{}, &report));
  EXPECT_EQ(report.bias_replaced, 1);
  EXPECT_EQ(report.intensity_replaced, 1);
  // The spike takes one end of the sorted window, so the median is the ramp
  // one rank beyond the centre: window [0, 28] (clipped) of the rising bias
  // -> its 15th value, sample 15; window [6, 36] of the falling intensity
  // -> sample 22.
  EXPECT_THAT(out.bias_hz[13], DoubleEq(0.01 * 15));
  EXPECT_THAT(out.intensity_v[21], DoubleEq(3.0 - 0.001 * 22));
  for (int i = 0; i < 40; ++i) {
    if (i != 13) {
      EXPECT_EQ(out.bias_hz[i], r.bias_hz[i]) << i;
    }
    if (i != 21) {
      EXPECT_EQ(out.intensity_v[i], r.intensity_v[i]) << i;
    }
  }
  EXPECT_EQ(out.t_s, r.t_s);
}

TEST(PreprocessTest, AveragesAfterDeglitching) {
  Record r = RampRecord(45);
  r.bias_hz[13] = 50.0;
  PreprocessOptions options;
  options.average_factor = 10;
  GYRO_ASSERT_OK_AND_ASSIGN(Record out, Preprocess(r, options));
  ASSERT_EQ(out.size(), 4u);  // 5 trailing samples dropped
  EXPECT_THAT(out.t_s, ElementsAre(4.5, 14.5, 24.5, 34.5));
  EXPECT_THAT(out.bias_hz[0], DoubleEq(0.01 * 4.5));
  // Block 1 holds the deglitched sample (0.15 instead of 0.13).
  EXPECT_THAT(out.bias_hz[1], DoubleEq(0.01 * 14.5 + 0.002));
  EXPECT_THAT(out.intensity_v[3], DoubleEq(3.0 - 0.001 * 34.5));
}

TEST(PreprocessTest, DeglitchCanBeDisabled) {
  Record r = RampRecord(20);
  r.bias_hz[5] = 50.0;
  PreprocessOptions options;
  options.deglitch = false;
  PreprocessReport report;
  report.bias_replaced = 99;
  GYRO_ASSERT_OK_AND_ASSIGN(Record out, Preprocess(r, options, &report));
  EXPECT_EQ(out.bias_hz[5], 50.0);
  EXPECT_EQ(report.bias_replaced, 0);
}

TEST(PreprocessTest, RejectsBadOptions) {
  const Record r = RampRecord(20);
  PreprocessOptions options;
  options.hampel_half_window = 0;
  EXPECT_THAT(Preprocess(r, options),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("hampel_half_window")));
  options.hampel_half_window = kMaxHampelHalfWindow + 1;
  EXPECT_THAT(Preprocess(r, options), StatusIs(absl::StatusCode::kInvalidArgument));
  options = {};
  options.hampel_threshold = 0.0;
  EXPECT_THAT(Preprocess(r, options),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("hampel_threshold")));
  options.hampel_threshold = std::nan("");
  EXPECT_THAT(Preprocess(r, options), StatusIs(absl::StatusCode::kInvalidArgument));
  options = {};
  options.average_factor = 0;
  EXPECT_THAT(Preprocess(r, options),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("average_factor")));
  options.average_factor = 21;
  EXPECT_THAT(Preprocess(r, options),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("record 'ramp': 20 samples")));
}

}  // namespace
}  // namespace gyrocomp
