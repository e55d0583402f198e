#include "core/nn/uniform_random.h"

#include <cstdint>

#include "gtest/gtest.h"

namespace gyrocomp {
namespace {

TEST(SplitMix64Test, MatchesReferenceSequence) {
  // First outputs of the reference splitmix64.c with state 0.
  SplitMix64 random(0);
  EXPECT_EQ(random.NextBits(), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(random.NextBits(), 0x6E789E6AA1B965F4ull);
  EXPECT_EQ(random.NextBits(), 0x06C45D188009454Full);
}

TEST(SplitMix64Test, SymmetricUnitIsExactMappingOfTopBits) {
  SplitMix64 bits(42);
  SplitMix64 unit(42);
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t m = bits.NextBits() >> 12;
    const double expected = (2.0 * static_cast<double>(m) + 1.0) / 0x1p52 - 1.0;
    ASSERT_EQ(unit.NextSymmetricUnit(), expected);
  }
}

TEST(SplitMix64Test, SymmetricUnitStaysInOpenIntervalWithMeanNearZero) {
  SplitMix64 random(7);
  double sum = 0.0;
  double low = 1.0;
  double high = -1.0;
  constexpr int kCount = 200000;
  for (int i = 0; i < kCount; ++i) {
    const double u = random.NextSymmetricUnit();
    ASSERT_GT(u, -1.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    low = std::min(low, u);
    high = std::max(high, u);
  }
  // Var U(-1,1) = 1/3, so the mean's std is ~0.0013.
  EXPECT_NEAR(sum / kCount, 0.0, 0.006);
  EXPECT_LT(low, -0.999);
  EXPECT_GT(high, 0.999);
}

}  // namespace
}  // namespace gyrocomp
