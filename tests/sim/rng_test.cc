#include "sim/rng.h"

#include <cmath>
#include <cstdint>
#include <vector>

#include "gtest/gtest.h"

namespace gyrocomp::sim {
namespace {

TEST(Fnv1a64Test, MatchesPublishedVectors) {
  EXPECT_EQ(Fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(Fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(Fnv1a64("foobar"), 0x85944171f73967e8ULL);
}

TEST(Mix64Test, IsSplitMix64Finaliser) {
  // SplitMix64 seeded with 0: first output.
  EXPECT_EQ(Mix64(0), 0xe220a8397b1dcdafULL);
  EXPECT_NE(Mix64(1), Mix64(2));
}

TEST(RngTest, EngineIsStandardMt19937_64) {
  // The C++ standard fixes the 10000th output of a default-seeded
  // mt19937_64 (seed 5489).
  Rng rng(5489);
  std::uint64_t v = 0;
  for (int i = 0; i < 10000; ++i) v = rng.NextU64();
  EXPECT_EQ(v, 9981545732273789042ULL);
}

TEST(RngTest, SameSeedSameSequenceDifferentSeedDifferent) {
  Rng a(42), b(42), c(43);
  bool any_difference = false;
  for (int i = 0; i < 100; ++i) {
    const double x = a.Normal();
    EXPECT_EQ(x, b.Normal());
    if (x != c.Normal()) any_difference = true;
  }
  EXPECT_TRUE(any_difference);
}

TEST(RngTest, UniformIsInUnitIntervalWithRightMoments) {
  Rng rng(7);
  constexpr int kN = 200000;
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < kN; ++i) {
    const double u = rng.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum_sq += u * u;
  }
  const double mean = sum / kN;
  const double var = sum_sq / kN - mean * mean;
  // Standard error of the mean is sqrt(1/12 / N) ~ 6.5e-4.
  EXPECT_NEAR(mean, 0.5, 3e-3);
  EXPECT_NEAR(var, 1.0 / 12.0, 2e-3);
}

TEST(RngTest, UniformRangeStaysInRange) {
  Rng rng(8);
  for (int i = 0; i < 10000; ++i) {
    const double u = rng.Uniform(-2.0, 3.0);
    ASSERT_GE(u, -2.0);
    ASSERT_LT(u, 3.0);
  }
}

TEST(RngTest, NormalHasUnitMomentsAndGaussianTails) {
  Rng rng(9);
  constexpr int kN = 200000;
  double sum = 0.0, sum_sq = 0.0, sum_4 = 0.0;
  int beyond_2sigma = 0;
  for (int i = 0; i < kN; ++i) {
    const double z = rng.Normal();
    sum += z;
    sum_sq += z * z;
    sum_4 += z * z * z * z;
    if (std::fabs(z) > 2.0) ++beyond_2sigma;
  }
  EXPECT_NEAR(sum / kN, 0.0, 0.01);
  EXPECT_NEAR(sum_sq / kN, 1.0, 0.015);
  EXPECT_NEAR(sum_4 / kN, 3.0, 0.1);  // Gaussian kurtosis
  // P(|z| > 2) = 0.0455 for a Gaussian.
  EXPECT_NEAR(static_cast<double>(beyond_2sigma) / kN, 0.0455, 0.003);
}

TEST(RngTest, IndexCoversRangeEvenly) {
  Rng rng(10);
  std::vector<int> counts(3, 0);
  constexpr int kN = 30000;
  for (int i = 0; i < kN; ++i) {
    const std::uint64_t k = rng.Index(3);
    ASSERT_LT(k, 3u);
    ++counts[k];
  }
  for (const int c : counts) EXPECT_NEAR(c, kN / 3, 400);
  EXPECT_EQ(rng.Index(1), 0u);
}

TEST(RngTest, SignIsBalanced) {
  Rng rng(11);
  int plus = 0;
  for (int i = 0; i < 10000; ++i) {
    const double s = rng.Sign();
    ASSERT_TRUE(s == 1.0 || s == -1.0);
    if (s > 0) ++plus;
  }
  EXPECT_NEAR(plus, 5000, 250);
}

}  // namespace
}  // namespace gyrocomp::sim
