#include "reproduction/bootstrap.h"

#include <vector>

#include "gtest/gtest.h"

namespace gyrocomp {
namespace {

TEST(BootstrapMedianTest, MedianOfOddAndEvenCounts) {
  EXPECT_EQ(Median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_EQ(Median({4.0, 1.0, 3.0, 2.0}), 2.5);
}

TEST(BootstrapMedianTest, IntervalHoldsTheMedianAndIsDeterministic) {
  std::vector<double> v;
  for (int k = 0; k < 30; ++k) v.push_back(1.0 + 0.01 * ((k * 7) % 30));
  const MedianInterval a = BootstrapMedian(v);
  const MedianInterval b = BootstrapMedian(v);
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_EQ(a.median, Median(v));
  EXPECT_LT(a.lo, a.median);
  EXPECT_GT(a.hi, a.median);
  EXPECT_GE(a.lo, 1.0);
  EXPECT_LE(a.hi, 1.29);
  // A uniform spread of 0.29 over 30 values: the median's standard error is
  // about 1.25 * 0.084 / sqrt(30) = 0.019, so the 95 % interval spans a few
  // hundredths, not the whole range.
  EXPECT_LT(a.hi - a.lo, 0.15);
  EXPECT_GT(a.hi - a.lo, 0.02);
}

TEST(BootstrapMedianTest, DegenerateInputs) {
  const MedianInterval none = BootstrapMedian({});
  EXPECT_EQ(none.median, 0.0);
  const MedianInterval one = BootstrapMedian({0.4});
  EXPECT_EQ(one.lo, 0.4);
  EXPECT_EQ(one.hi, 0.4);
}

}  // namespace
}  // namespace gyrocomp
