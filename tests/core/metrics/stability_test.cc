#include "core/metrics/stability.h"

#include <cmath>
#include <limits>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::StatusIs;

TEST(BiasStabilityTest, StdOfBlockMeans) {
  // 1 s samples, 2 s blocks: means 2, 6, 2 (the trailing 100 is dropped).
  // Sample std: mean 10/3, Σ dev² = 16/9 + 64/9 + 16/9 = 96/9, / 2 -> 16/3.
  const std::vector<double> v = {1, 3, 5, 7, 2, 2, 100};
  GYRO_ASSERT_OK_AND_ASSIGN(BiasStabilityResult r, BiasStability(v, 1.0, 2.0));
  EXPECT_DOUBLE_EQ(r.stability_hz, std::sqrt(16.0 / 3.0));
  EXPECT_EQ(r.samples_per_block, 2);
  EXPECT_EQ(r.averaging_s, 2.0);
  EXPECT_EQ(r.num_blocks, 3);
}

TEST(BiasStabilityTest, TenSecondAveragingOfAlternatingNoise) {
  // ±a alternating averages to exactly 0 over any even block, while a slow
  // ramp of 0.01 Hz per sample survives: block means 10 apart * 0.01.
  std::vector<double> v;
  for (int i = 0; i < 1000; ++i) v.push_back((i % 2 == 0 ? 0.5 : -0.5) + 0.01 * i);
  GYRO_ASSERT_OK_AND_ASSIGN(BiasStabilityResult r,
                            BiasStability(v, 1.0, kShortStabilityAveragingS));
  EXPECT_EQ(r.num_blocks, 100);
  // Means form an arithmetic sequence with step 0.1 over 100 blocks:
  // sample std = 0.1 * sqrt(100 * 101 / 12).
  EXPECT_NEAR(r.stability_hz, 0.1 * std::sqrt(100.0 * 101.0 / 12.0), 1e-9);
  // 0.5 s samples: 20 per block, 50 blocks.
  GYRO_ASSERT_OK_AND_ASSIGN(r, BiasStability(v, 0.5, 10.0));
  EXPECT_EQ(r.samples_per_block, 20);
  EXPECT_EQ(r.num_blocks, 50);
  EXPECT_NEAR(r.stability_hz, 0.2 * std::sqrt(50.0 * 51.0 / 12.0), 1e-9);
}

TEST(BiasStabilityTest, RoundsBlockToWholeSamples) {
  const std::vector<double> v(100, 1.0);
  GYRO_ASSERT_OK_AND_ASSIGN(BiasStabilityResult r, BiasStability(v, 3.0, 10.0));
  EXPECT_EQ(r.samples_per_block, 3);
  EXPECT_EQ(r.averaging_s, 9.0);
  EXPECT_EQ(r.stability_hz, 0.0);  // constant bias: zero, not NaN
}

TEST(BiasStabilityTest, Errors) {
  const std::vector<double> v(100, 1.0);
  EXPECT_THAT(BiasStability(v, 0.0, 10.0), StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(BiasStability(v, std::nan(""), 10.0), StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(BiasStability(v, 1.0, -1.0), StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(BiasStability(v, 1.0, std::numeric_limits<double>::infinity()),
              StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(BiasStability(v, 10.0, 4.0),  // rounds to 0 samples
              StatusIs(absl::StatusCode::kInvalidArgument));
  // 100 samples hold two 50 s blocks but not two 51 s blocks.
  EXPECT_TRUE(BiasStability(v, 1.0, 50.0).ok());
  EXPECT_THAT(BiasStability(v, 1.0, 51.0), StatusIs(absl::StatusCode::kOutOfRange));
  EXPECT_THAT(BiasStability(std::vector<double>{}, 1.0, 1.0),
              StatusIs(absl::StatusCode::kOutOfRange));
}

}  // namespace
}  // namespace gyrocomp
