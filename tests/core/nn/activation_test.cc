#include "core/nn/activation.h"

#include <cmath>
#include <limits>

#include "gtest/gtest.h"

namespace gyrocomp {
namespace {

// Reference: long double tanh (64-bit mantissa on x86-64; elsewhere at
// least double, where the bound below still holds against a correctly
// rounded libm to within its own ulp).
double RelativeError(double z) {
  const long double exact = std::tanh(static_cast<long double>(z));
  if (exact == 0.0L) return Tanh(z) == 0.0 ? 0.0 : 1.0;
  return static_cast<double>(std::fabs((Tanh(z) - exact) / exact));
}

TEST(TanhTest, RelativeErrorBelow1e15OnDenseGrid) {
  double worst = 0.0;
  for (int i = -400000; i <= 400000; ++i) {
    const double z = i * 6.25e-5;  // [-25, 25]
    worst = std::max(worst, RelativeError(z));
  }
  EXPECT_LT(worst, 1e-15);
}

TEST(TanhTest, RelativeErrorBelow1e15NearZero) {
  double worst = 0.0;
  for (double z = 1e-300; z < 1.0; z *= 1.37) {
    worst = std::max(worst, RelativeError(z));
    worst = std::max(worst, RelativeError(-z));
  }
  EXPECT_LT(worst, 1e-15);
}

TEST(TanhTest, OddAndExactAtSpecialPoints) {
  for (double z : {1e-8, 0.1, 0.5, 1.0, 3.0, 7.5, 18.0}) {
    EXPECT_EQ(Tanh(-z), -Tanh(z)) << z;
  }
  EXPECT_EQ(Tanh(0.0), 0.0);
  EXPECT_TRUE(std::signbit(Tanh(-0.0)));
  // Saturation: everything from |z| = 18.3 on returns tanh(18.3) rounded,
  // 1 - 2^-52 (within 2.2e-16 of the true value).
  EXPECT_EQ(Tanh(18.3), 1.0 - 0x1p-52);
  EXPECT_EQ(Tanh(20.0), 1.0 - 0x1p-52);
  EXPECT_EQ(Tanh(1e300), 1.0 - 0x1p-52);
  EXPECT_EQ(Tanh(-1e300), -(1.0 - 0x1p-52));
  EXPECT_LT(Tanh(18.0), Tanh(18.3));
  EXPECT_EQ(Tanh(5e-324), 5e-324);  // tanh(z) = z for tiny z, even subnormal
}

TEST(TanhTest, NonFiniteInputGivesNan) {
  EXPECT_TRUE(std::isnan(Tanh(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(std::isnan(Tanh(std::numeric_limits<double>::infinity())));
  EXPECT_TRUE(std::isnan(Tanh(-std::numeric_limits<double>::infinity())));
}

// Not strictly monotone: where k = round(2|z| / ln 2) changes, the
// reconstruction 2^k expm1(r) + 2^k - 1 may land one ulp lower. Never more.
TEST(TanhTest, NeverStepsBackMoreThanOneUlpAcrossReductionSteps) {
  int steps_back = 0;
  for (int k = 1; k <= 53; ++k) {
    double z = (k - 0.5) * 0.34657359027997264 - 1e-10;  // (k - 1/2) ln2 / 2
    double previous = Tanh(z);
    for (int i = 0; i < 20000; ++i) {
      z = std::nextafter(z, 100.0);
      const double value = Tanh(z);
      ASSERT_GE(value, std::nextafter(previous, -1.0)) << "k " << k << " z " << z;
      if (value < previous) ++steps_back;
      previous = value;
    }
  }
  EXPECT_LT(steps_back, 53 * 20000 / 20);
}

TEST(TanhTest, NonDecreasingOnCoarseGrid) {
  double previous = Tanh(-21.0);
  for (int i = -210000; i <= 210000; ++i) {
    const double value = Tanh(i * 1e-4);
    ASSERT_GE(value, std::nextafter(previous, -1.0)) << i * 1e-4;
    previous = value;
  }
}

}  // namespace
}  // namespace gyrocomp
