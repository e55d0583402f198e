#include "core/metrics/score.h"

#include <cmath>
#include <limits>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::IsOk;
using ::gyrocomp::testing::StatusIs;
using ::testing::HasSubstr;

constexpr double kA = 0.5;   // alternating residual, Hz (exact in binary)
constexpr double kR = 1e-3;  // drift rate, Hz per sample

// A record whose drift is a ramp r t and whose compensation removed exactly
// the ramp: bias_t = r t ± a, compensated_t = ± a (t = 0 .. n-1, 1 s).
struct Synthetic {
  std::vector<double> t_s, bias_hz, compensated_hz;
};
Synthetic MakeSynthetic(int n, double offset_hz = 0.0) {
  Synthetic s;
  for (int t = 0; t < n; ++t) {
    const double alt = t % 2 == 0 ? kA : -kA;
    s.t_s.push_back(t);
    s.bias_hz.push_back(offset_hz + kR * t + alt);
    s.compensated_hz.push_back(offset_hz + alt);
  }
  return s;
}

TEST(ScoreCompensationTest, SyntheticRampKnownAnswer) {
  const int n = 1000;
  const Synthetic s = MakeSynthetic(n);
  ASSERT_THAT(ValidateScoreInputs(s.t_s, s.bias_hz, s.compensated_hz, 0.0), IsOk());
  const RecordScore score = ScoreCompensation(s.t_s, s.bias_hz, s.compensated_hz, 0.0);
  EXPECT_EQ(score.num_samples, n);
  EXPECT_EQ(score.sample_period_s, 1.0);  // estimated from t_s

  // Before: Σ (x - x̄)^2 = r² n(n²-1)/12 + 2 r Σ t alt_t + n a², with
  // Σ t alt_t = -a n / 2 for even n.
  const double nn = n;
  const double before_var =
      (kR * kR * nn * (nn * nn - 1.0) / 12.0 - kR * kA * nn + nn * kA * kA) / (nn - 1.0);
  EXPECT_NEAR(score.std_before_hz, std::sqrt(before_var), 1e-12);
  const double after = kA * std::sqrt(nn / (nn - 1.0));
  EXPECT_NEAR(score.std_after_hz, after, 1e-12);
  EXPECT_NEAR(score.ratio, after / std::sqrt(before_var), 1e-12);

  // Steps of the compensated bias alternate ±2a.
  EXPECT_EQ(score.num_steps, n - 2);
  EXPECT_DOUBLE_EQ(score.step_rmse_hz, 2.0 * kA);

  // 10 s blocks: ramp means 10 r apart over 100 blocks; residual averages
  // to exactly zero over an even block.
  ASSERT_TRUE(score.stability_10s_before_hz.has_value());
  ASSERT_TRUE(score.stability_10s_after_hz.has_value());
  EXPECT_NEAR(*score.stability_10s_before_hz, 10 * kR * std::sqrt(100.0 * 101.0 / 12.0), 1e-12);
  EXPECT_EQ(*score.stability_10s_after_hz, 0.0);
  EXPECT_EQ(score.stability_10s_blocks, 100);
  ASSERT_TRUE(score.stability_100s_before_hz.has_value());
  EXPECT_NEAR(*score.stability_100s_before_hz, 100 * kR * std::sqrt(10.0 * 11.0 / 12.0), 1e-12);
  EXPECT_EQ(*score.stability_100s_after_hz, 0.0);
  EXPECT_EQ(score.stability_100s_blocks, 10);

  // Allan: octave grid up to m = 256 (2 * 512 + 1 > 1000).
  ASSERT_EQ(score.adev_before.size(), 9u);
  ASSERT_EQ(score.adev_after.size(), 9u);
  // After: ± a alternating -> sqrt(2) a at m = 1, exactly 0 at even m.
  EXPECT_NEAR(score.adev_after[0].adev_hz, std::sqrt(2.0) * kA, 1e-12);
  for (std::size_t k = 1; k < 9; ++k) {
    const AllanPoint& before = score.adev_before[k];
    const AllanPoint& after_point = score.adev_after[k];
    const int m = 1 << k;
    EXPECT_EQ(before.averaging_factor, m);
    EXPECT_EQ(before.tau_s, m);
    EXPECT_EQ(after_point.tau_s, m);
    EXPECT_NEAR(after_point.adev_hz, 0.0, 1e-12) << m;
    // Before at even m: only the ramp is left, r m / sqrt(2).
    EXPECT_NEAR(before.adev_hz, kR * m / std::sqrt(2.0), 1e-9) << m;
    EXPECT_EQ(before.num_terms, n - 2 * m + 1);
  }
}

TEST(ScoreCompensationTest, ExplicitSamplePeriodScalesTauAndStability) {
  const Synthetic s = MakeSynthetic(1000);
  // Say the samples are 0.1 s apart: 10 s blocks hold 100 samples.
  const RecordScore score = ScoreCompensation(s.t_s, s.bias_hz, s.compensated_hz, 0.1);
  EXPECT_EQ(score.sample_period_s, 0.1);
  EXPECT_EQ(score.stability_10s_blocks, 10);
  EXPECT_FALSE(score.stability_100s_before_hz.has_value());
  EXPECT_EQ(score.stability_100s_blocks, 0);
  EXPECT_DOUBLE_EQ(score.adev_before[3].tau_s, 0.8);
}

TEST(ScoreCompensationTest, ShortRecordsHaveNoStability) {
  const Synthetic s = MakeSynthetic(19);
  RecordScore score = ScoreCompensation(s.t_s, s.bias_hz, s.compensated_hz, 1.0);
  EXPECT_FALSE(score.stability_10s_before_hz.has_value());
  EXPECT_FALSE(score.stability_10s_after_hz.has_value());
  EXPECT_FALSE(score.stability_100s_before_hz.has_value());
  const Synthetic s20 = MakeSynthetic(20);
  score = ScoreCompensation(s20.t_s, s20.bias_hz, s20.compensated_hz, 1.0);
  EXPECT_TRUE(score.stability_10s_before_hz.has_value());
  EXPECT_EQ(score.stability_10s_blocks, 2);
  EXPECT_FALSE(score.stability_100s_after_hz.has_value());
  // Samples slower than the averaging: no 10 s figure even when long.
  const Synthetic slow = MakeSynthetic(100);
  score = ScoreCompensation(slow.t_s, slow.bias_hz, slow.compensated_hz, 20.0);
  EXPECT_FALSE(score.stability_10s_before_hz.has_value());
  EXPECT_TRUE(score.stability_100s_before_hz.has_value());  // 5 per block
}

TEST(ScoreCompensationTest, RatioIsNeverNaN) {
  const std::vector<double> t = {0, 1, 2, 3};
  const std::vector<double> flat = {1, 1, 1, 1};
  const std::vector<double> moving = {1, 2, 1, 2};
  EXPECT_EQ(ScoreCompensation(t, flat, flat, 1.0).ratio, 1.0);
  EXPECT_EQ(ScoreCompensation(t, flat, moving, 1.0).ratio, std::numeric_limits<double>::infinity());
}

TEST(ValidateScoreInputsTest, Errors) {
  const Synthetic s = MakeSynthetic(10);
  std::vector<double> short_comp = s.compensated_hz;
  short_comp.pop_back();
  EXPECT_THAT(ValidateScoreInputs(s.t_s, s.bias_hz, short_comp, 1.0),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("lengths differ")));
  const std::vector<double> two = {0.0, 1.0};
  EXPECT_THAT(ValidateScoreInputs(two, two, two, 1.0),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("at least 3")));
  std::vector<double> bad = s.compensated_hz;
  bad[4] = std::nan("");
  EXPECT_THAT(
      ValidateScoreInputs(s.t_s, s.bias_hz, bad, 1.0),
      StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("sample 4: compensated_bias_hz")));
  std::vector<double> t = s.t_s;
  t[6] = t[5];
  EXPECT_THAT(ValidateScoreInputs(t, s.bias_hz, s.compensated_hz, 1.0),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("sample 6: t_s")));
  EXPECT_THAT(ValidateScoreInputs(s.t_s, s.bias_hz, s.compensated_hz,
                                  std::numeric_limits<double>::infinity()),
              StatusIs(absl::StatusCode::kInvalidArgument));
}

TEST(AggregateScoresTest, PoolsByHand) {
  RecordScore a;
  a.num_samples = 11;
  a.std_before_hz = 2.0;
  a.std_after_hz = 1.0;
  a.num_steps = 9;
  a.step_rmse_hz = 3.0;
  a.stability_10s_before_hz = 2.0;
  a.stability_10s_after_hz = 0.5;
  a.stability_10s_blocks = 3;
  a.adev_before = {{1, 1.0, 2.0, 8}};
  RecordScore b;
  b.num_samples = 21;
  b.std_before_hz = 4.0;
  b.std_after_hz = 1.0;
  b.num_steps = 19;
  b.step_rmse_hz = 1.0;
  b.stability_10s_before_hz = 1.0;
  b.stability_10s_after_hz = 0.5;
  b.stability_10s_blocks = 5;
  b.stability_100s_before_hz = 7.0;
  b.stability_100s_after_hz = 6.0;
  b.stability_100s_blocks = 2;
  b.adev_before = {{1, 1.0, 1.0, 18}, {2, 2.0, 3.0, 4}};

  const OverallScore o = AggregateScores({a, b});
  EXPECT_EQ(o.num_records, 2);
  EXPECT_EQ(o.num_samples, 32);
  // sqrt((10 * 4 + 20 * 16) / 30) = sqrt(12).
  EXPECT_DOUBLE_EQ(o.std_before_hz, std::sqrt(12.0));
  EXPECT_DOUBLE_EQ(o.std_after_hz, 1.0);
  EXPECT_DOUBLE_EQ(o.ratio, 1.0 / std::sqrt(12.0));
  EXPECT_EQ(o.num_steps, 28);
  EXPECT_DOUBLE_EQ(o.step_rmse_hz, std::sqrt((9.0 * 9.0 + 19.0 * 1.0) / 28.0));
  // Weights blocks - 1 = 2 and 4.
  EXPECT_DOUBLE_EQ(*o.stability_10s_before_hz, std::sqrt((2 * 4.0 + 4 * 1.0) / 6));
  EXPECT_DOUBLE_EQ(*o.stability_10s_after_hz, 0.5);
  EXPECT_DOUBLE_EQ(*o.stability_100s_before_hz, 7.0);
  EXPECT_DOUBLE_EQ(*o.stability_100s_after_hz, 6.0);
  ASSERT_EQ(o.adev_before.size(), 2u);
  EXPECT_EQ(o.adev_before[0].tau_s, 1.0);
  EXPECT_DOUBLE_EQ(o.adev_before[0].adev_hz, std::sqrt((8 * 4.0 + 18 * 1.0) / 26));
  EXPECT_EQ(o.adev_before[0].num_terms, 26);
  EXPECT_EQ(o.adev_before[1].tau_s, 2.0);
  EXPECT_DOUBLE_EQ(o.adev_before[1].adev_hz, 3.0);
  EXPECT_EQ(o.adev_before[1].num_terms, 4);
  EXPECT_TRUE(o.adev_after.empty());
}

TEST(AggregateScoresTest, OffsetsBetweenRecordsDoNotCount) {
  // Two perfectly compensated records 100 Hz apart: concatenated, their std
  // would be ~50 Hz; pooled it is the residual alone.
  const Synthetic low = MakeSynthetic(400, 0.0);
  const Synthetic high = MakeSynthetic(400, 100.0);
  const RecordScore a = ScoreCompensation(low.t_s, low.bias_hz, low.compensated_hz, 1.0);
  const RecordScore b = ScoreCompensation(high.t_s, high.bias_hz, high.compensated_hz, 1.0);
  const OverallScore o = AggregateScores({a, b});
  EXPECT_NEAR(o.std_after_hz, kA * std::sqrt(400.0 / 399.0), 1e-9);
  EXPECT_NEAR(o.std_before_hz, a.std_before_hz, 1e-9);
  EXPECT_DOUBLE_EQ(o.step_rmse_hz, 2.0 * kA);
  EXPECT_EQ(o.adev_after.size(), a.adev_after.size());
  EXPECT_EQ(o.adev_after[0].num_terms, 2 * a.adev_after[0].num_terms);
}

TEST(AggregateScoresTest, EmptyInput) {
  const OverallScore o = AggregateScores({});
  EXPECT_EQ(o.num_records, 0);
  EXPECT_EQ(o.std_before_hz, 0.0);
  EXPECT_EQ(o.ratio, 1.0);
  EXPECT_EQ(o.step_rmse_hz, 0.0);
  EXPECT_FALSE(o.stability_10s_before_hz.has_value());
  EXPECT_TRUE(o.adev_before.empty());
}

}  // namespace
}  // namespace gyrocomp
