#include "core/metrics/allan_accumulator.h"

#include <cstddef>
#include <random>
#include <span>
#include <vector>

#include "core/metrics/allan.h"
#include "gtest/gtest.h"

namespace gyrocomp {
namespace {

std::vector<double> RandomWalkPlusNoise(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<double> y(n);
  double walk = 3.0;
  for (double& v : y) {
    walk += noise(rng) * 0.1;
    v = walk + noise(rng);
  }
  return y;
}

TEST(AllanAccumulatorTest, EqualsAllanDeviationAtEveryOctaveOfOneRecord) {
  const std::vector<double> y = RandomWalkPlusNoise(5000, 7);
  AllanAccumulator acc;
  for (double v : y) acc.Add(v);
  for (int k = 0; k < kAllanOctaves; ++k) {
    const int m = 1 << k;
    absl::StatusOr<double> batch = AllanDeviation(y, m);
    if (!batch.ok()) {
      EXPECT_FALSE(acc.sums().Deviation(k).has_value()) << "m = " << m;
      continue;
    }
    ASSERT_TRUE(acc.sums().Deviation(k).has_value()) << "m = " << m;
    EXPECT_NEAR(*acc.sums().Deviation(k), *batch, 1e-9 * *batch) << "m = " << m;
    EXPECT_EQ(acc.sums().num_diffs[k], static_cast<std::int64_t>(y.size() / m) - 1);
  }
}

TEST(AllanAccumulatorTest, Nbs14) {
  const std::vector<double> nbs14 = {892, 809, 823, 798, 671, 644, 883, 903, 677};
  AllanAccumulator acc;
  for (double v : nbs14) acc.Add(v);
  EXPECT_NEAR(*acc.sums().Deviation(0), 91.22945, 0.5e-5);
  EXPECT_NEAR(*acc.sums().Deviation(1), 115.8082, 0.5e-4);
}

TEST(AllanAccumulatorTest, RecordsDoNotDifferenceAcrossTheBoundary) {
  AllanAccumulator acc;
  for (int i = 0; i < 8; ++i) acc.Add(0.0);
  acc.StartRecord();
  for (int i = 0; i < 8; ++i) acc.Add(100.0);
  // Two constant records: every difference within a record is 0.
  EXPECT_EQ(*acc.sums().Deviation(0), 0.0);
  EXPECT_EQ(acc.sums().num_diffs[0], 14);
  EXPECT_EQ(acc.sums().num_diffs[2], 2);
  EXPECT_EQ(acc.sums().num_diffs[3], 0);
}

TEST(AllanAccumulatorTest, TakenSumsAddUpToTheWhole) {
  const std::vector<double> y = RandomWalkPlusNoise(3000, 11);
  AllanAccumulator whole;
  AllanAccumulator pieces;
  AllanSums total;
  for (std::size_t i = 0; i < y.size(); ++i) {
    whole.Add(y[i]);
    pieces.Add(y[i]);
    if (i % 977 == 0) total.Add(pieces.TakeSums());
  }
  total.Add(pieces.TakeSums());
  for (int k = 0; k < kAllanOctaves; ++k) {
    EXPECT_EQ(total.num_diffs[k], whole.sums().num_diffs[k]);
    EXPECT_NEAR(total.sum_sq_diff[k], whole.sums().sum_sq_diff[k],
                1e-12 * whole.sums().sum_sq_diff[k]);
  }
  EXPECT_EQ(pieces.sums().num_diffs[0], 0);
}

}  // namespace
}  // namespace gyrocomp
