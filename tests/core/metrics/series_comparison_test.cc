#include "core/metrics/series_comparison.h"

#include <cmath>
#include <cstdint>
#include <vector>

#include "gtest/gtest.h"

namespace gyrocomp {
namespace {

TEST(SeriesComparisonTest, StdAndFlagsOfBothSeries) {
  const std::vector<double> p = {1.0, 2.0, 3.0, 4.0};
  const std::vector<double> s = {2.0, 2.0, 2.0, 2.5};
  const std::vector<std::uint32_t> pf = {0, 1, 0, 0};
  const std::vector<std::uint32_t> sf = {4, 4, 0, 0};
  ComparisonAccumulator acc;
  acc.Add(p, s, pf, sf);
  EXPECT_EQ(acc.pending_samples(), 4);
  const ComparisonSums sums = acc.TakeSums();
  EXPECT_EQ(sums.samples, 4);
  EXPECT_NEAR(*sums.primary.Std(sums.samples), std::sqrt(1.25), 1e-12);
  EXPECT_NEAR(*sums.shadow.Std(sums.samples), std::sqrt(0.046875), 1e-12);
  EXPECT_EQ(sums.primary.flagged, 1);
  EXPECT_EQ(sums.shadow.flagged, 2);
  EXPECT_EQ(sums.primary.allan.num_diffs[0], 3);
  EXPECT_EQ(acc.pending_samples(), 0);
}

TEST(SeriesComparisonTest, SumsOfTwoStreamsAdd) {
  ComparisonAccumulator a;
  ComparisonAccumulator b;
  const std::vector<double> x = {1.0, 3.0};
  const std::vector<std::uint32_t> none = {0, 0};
  a.Add(x, x, none, none);
  b.Add(x, x, none, none);
  ComparisonSums total = a.TakeSums();
  total.Add(b.TakeSums());
  EXPECT_EQ(total.samples, 4);
  EXPECT_EQ(total.primary.sum, 8.0);
  EXPECT_EQ(total.shadow.sum_sq, 20.0);
  EXPECT_EQ(total.primary.allan.num_diffs[0], 2);
  EXPECT_NEAR(*total.primary.allan.Deviation(0), std::sqrt(4.0 / 2.0), 1e-12);
}

TEST(SeriesComparisonTest, NoSamplesNoStd) {
  SeriesSums empty;
  EXPECT_FALSE(empty.Std(0).has_value());
  EXPECT_FALSE(empty.allan.Deviation(0).has_value());
}

}  // namespace
}  // namespace gyrocomp
