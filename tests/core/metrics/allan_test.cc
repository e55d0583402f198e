#include "core/metrics/allan.h"

#include <cmath>
#include <random>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::StatusIs;
using ::testing::ElementsAre;

// NBS14 frequency data set (NIST SP 1065, Table 31).
const std::vector<double> kNbs14 = {892, 809, 823, 798, 671, 644, 883, 903, 677};

TEST(AllanTest, Nbs14NonOverlapping) {
  GYRO_ASSERT_OK_AND_ASSIGN(double adev1, AllanDeviation(kNbs14, 1));
  GYRO_ASSERT_OK_AND_ASSIGN(double adev2, AllanDeviation(kNbs14, 2));
  // Published: 91.22945 and 115.8082; agree to every printed digit.
  EXPECT_NEAR(adev1, 91.22945, 0.5e-5);
  EXPECT_NEAR(adev2, 115.8082, 0.5e-4);
}

TEST(AllanTest, Nbs14Overlapping) {
  GYRO_ASSERT_OK_AND_ASSIGN(double adev1, OverlappingAllanDeviation(kNbs14, 1));
  GYRO_ASSERT_OK_AND_ASSIGN(double adev2, OverlappingAllanDeviation(kNbs14, 2));
  EXPECT_NEAR(adev1, 91.22945, 0.5e-5);
  EXPECT_NEAR(adev2, 85.95287, 0.5e-5);
}

// Straight from the NIST SP 1065 overlapping formula, O(n m).
double BruteOverlapping(const std::vector<double>& y, int m) {
  const int n = static_cast<int>(y.size());
  double total = 0.0;
  for (int j = 0; j <= n - 2 * m; ++j) {
    double inner = 0.0;
    for (int i = j; i < j + m; ++i) inner += y[i + m] - y[i];
    total += inner * inner;
  }
  return std::sqrt(total / (2.0 * m * m * (n - 2 * m + 1)));
}

TEST(AllanTest, OverlappingMatchesFormulaAndIgnoresOffset) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<double> y(1001);
  double walk = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    walk += noise(rng) * 0.1;
    y[i] = 0.2 + walk + noise(rng) + 1e-5 * static_cast<double>(i);
  }
  std::vector<double> shifted = y;
  for (double& v : shifted) v += 1e6;  // a large common offset
  for (int m : {1, 2, 3, 7, 64, 250, 500}) {
    GYRO_ASSERT_OK_AND_ASSIGN(double adev, OverlappingAllanDeviation(y, m));
    const double expected = BruteOverlapping(y, m);
    EXPECT_NEAR(adev, expected, expected * 1e-10) << m;
    GYRO_ASSERT_OK_AND_ASSIGN(double adev_shifted, OverlappingAllanDeviation(shifted, m));
    // The offset costs the input its low digits (ulp(1e6) = 1.2e-10), not
    // the algorithm.
    EXPECT_NEAR(adev_shifted, expected, expected * 1e-6) << m;
  }
}

TEST(AllanTest, WhiteNoiseFallsAsOneOverSqrtTau) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> y(1 << 16);
  for (double& v : y) v = noise(rng);
  // White frequency noise: ADEV(m) = sigma / sqrt(m).
  for (int m : {1, 4, 16, 64}) {
    GYRO_ASSERT_OK_AND_ASSIGN(double adev, OverlappingAllanDeviation(y, m));
    EXPECT_NEAR(adev * std::sqrt(m), 1.0, 0.05) << m;
    GYRO_ASSERT_OK_AND_ASSIGN(double nonoverlapping, AllanDeviation(y, m));
    EXPECT_NEAR(nonoverlapping * std::sqrt(m), 1.0, 0.1) << m;
  }
}

TEST(AllanTest, Errors) {
  EXPECT_THAT(AllanDeviation(kNbs14, 0), StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(OverlappingAllanDeviation(kNbs14, -1), StatusIs(absl::StatusCode::kInvalidArgument));
  // Non-overlapping needs two blocks: n >= 2m.
  EXPECT_TRUE(AllanDeviation(kNbs14, 4).ok());
  EXPECT_THAT(AllanDeviation(kNbs14, 5), StatusIs(absl::StatusCode::kOutOfRange));
  // Overlapping needs n >= 2m + 1.
  EXPECT_TRUE(OverlappingAllanDeviation(kNbs14, 4).ok());
  EXPECT_THAT(OverlappingAllanDeviation(std::vector<double>(8, 1.0), 4),
              StatusIs(absl::StatusCode::kOutOfRange));
  EXPECT_THAT(AllanDeviation(std::vector<double>{}, 1), StatusIs(absl::StatusCode::kOutOfRange));
}

TEST(AllanTest, OctaveGrid) {
  EXPECT_TRUE(OctaveTauGrid(0).empty());
  EXPECT_TRUE(OctaveTauGrid(2).empty());
  EXPECT_THAT(OctaveTauGrid(3), ElementsAre(1));
  EXPECT_THAT(OctaveTauGrid(8), ElementsAre(1, 2));
  EXPECT_THAT(OctaveTauGrid(9), ElementsAre(1, 2, 4));
  EXPECT_THAT(OctaveTauGrid(1000), ElementsAre(1, 2, 4, 8, 16, 32, 64, 128, 256));
}

TEST(AllanTest, CurveOnNbs14) {
  const std::vector<AllanPoint> curve = OverlappingAllanCurve(kNbs14, 0.5);
  ASSERT_EQ(curve.size(), 3u);
  EXPECT_EQ(curve[0].averaging_factor, 1);
  EXPECT_EQ(curve[0].tau_s, 0.5);
  EXPECT_NEAR(curve[0].adev_hz, 91.22945, 0.5e-5);
  EXPECT_EQ(curve[0].num_terms, 8);
  EXPECT_EQ(curve[1].tau_s, 1.0);
  EXPECT_NEAR(curve[1].adev_hz, 85.95287, 0.5e-5);
  EXPECT_EQ(curve[1].num_terms, 6);
  EXPECT_EQ(curve[2].tau_s, 2.0);
  EXPECT_EQ(curve[2].num_terms, 2);
  GYRO_ASSERT_OK_AND_ASSIGN(double adev4, OverlappingAllanDeviation(kNbs14, 4));
  EXPECT_EQ(curve[2].adev_hz, adev4);
  EXPECT_TRUE(OverlappingAllanCurve(std::vector<double>{1.0, 2.0}, 1.0).empty());
}

}  // namespace
}  // namespace gyrocomp
