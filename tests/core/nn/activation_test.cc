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
  EXPECT_EQ(Tanh(20.0), 1.0);
  EXPECT_EQ(Tanh(1e300), 1.0);
  EXPECT_EQ(Tanh(-1e300), -1.0);
  EXPECT_EQ(Tanh(5e-324), 5e-324);  // tanh(z) = z for tiny z, even subnormal
}

TEST(TanhTest, NonFiniteInputGivesNan) {
  EXPECT_TRUE(std::isnan(Tanh(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(std::isnan(Tanh(std::numeric_limits<double>::infinity())));
  EXPECT_TRUE(std::isnan(Tanh(-std::numeric_limits<double>::infinity())));
}

TEST(TanhTest, MonotoneNonDecreasing) {
  double previous = Tanh(-21.0);
  for (int i = -210000; i <= 210000; ++i) {
    const double value = Tanh(i * 1e-4);
    ASSERT_GE(value, previous) << i * 1e-4;
    previous = value;
  }
}

}  // namespace
}  // namespace gyrocomp
