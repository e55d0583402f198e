#include "core/metrics/statistics.h"

#include <cmath>
#include <vector>

#include "gtest/gtest.h"

namespace gyrocomp {
namespace {

TEST(StatisticsTest, ByHand) {
  const std::vector<double> v = {2, 4, 4, 4, 5, 5, 7, 9};
  EXPECT_DOUBLE_EQ(Mean(v), 5.0);
  // Σ (x - 5)^2 = 32; sample variance 32 / 7.
  EXPECT_DOUBLE_EQ(Variance(v), 32.0 / 7.0);
  EXPECT_DOUBLE_EQ(StdDev(v), std::sqrt(32.0 / 7.0));
  // Σ x^2 = 232.
  EXPECT_DOUBLE_EQ(Rms(v), std::sqrt(232.0 / 8.0));
  EXPECT_DOUBLE_EQ(Rms(std::vector<double>{-3.0, 3.0}), 3.0);
}

TEST(StatisticsTest, LargeOffsetDoesNotCancelSmallSpread) {
  // 1e9 Hz offset, spread of 1e-3: a one-pass Σx² - n mean² formula loses
  // every digit here.
  std::vector<double> v;
  std::vector<double> spread;  // v - 1e9, exact (Sterbenz)
  for (int i = 0; i < 1000; ++i) {
    v.push_back(1e9 + (i % 2 == 0 ? 1e-3 : -1e-3));
    spread.push_back(v.back() - 1e9);
  }
  const double expected = StdDev(spread);
  // The stored values are 1e9 ± ~1e-3 rounded to ulp(1e9) = 1.2e-7.
  EXPECT_NEAR(expected, 1e-3, 1e-6);
  EXPECT_NEAR(StdDev(v), expected, expected * 1e-9);
}

TEST(StatisticsTest, RobustStdIgnoresOutliers) {
  // median 3; |x - 3| = {2, 1, 0, 1, 97}, median 1.
  EXPECT_DOUBLE_EQ(RobustStd({1.0, 2.0, 3.0, 4.0, 100.0}), 1.4826);
  EXPECT_DOUBLE_EQ(RobustStd({5.0, 5.0, 5.0}), 0.0);
  EXPECT_EQ(RobustStd({}), 0.0);
}

TEST(StatisticsTest, TooFewValuesGiveNaN) {
  EXPECT_TRUE(std::isnan(Mean(std::vector<double>{})));
  EXPECT_TRUE(std::isnan(Rms(std::vector<double>{})));
  EXPECT_TRUE(std::isnan(Variance(std::vector<double>{1.0})));
  EXPECT_TRUE(std::isnan(StdDev(std::vector<double>{1.0})));
  EXPECT_DOUBLE_EQ(StdDev(std::vector<double>{1.0, 3.0}), std::sqrt(2.0));
}

}  // namespace
}  // namespace gyrocomp
