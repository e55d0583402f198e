#include "core/data/format_double.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "gtest/gtest.h"

namespace gyrocomp {
namespace {

double ReadBack(const std::string& text) {
  double value = 0.0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  EXPECT_EQ(result.ec, std::errc()) << text;
  EXPECT_EQ(result.ptr, text.data() + text.size()) << text;
  return value;
}

TEST(FormatDoubleTest, ShortestText) {
  EXPECT_EQ(FormatDouble(0.1), "0.1");
  EXPECT_EQ(FormatDouble(-2.5), "-2.5");
  EXPECT_EQ(FormatDouble(1e300), "1e+300");
  EXPECT_EQ(FormatDouble(0.1 + 0.2), "0.30000000000000004");
}

TEST(FormatDoubleTest, RoundTripsBitExactly) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::uint64_t> bits;
  int checked = 0;
  while (checked < 20000) {
    const std::uint64_t pattern = bits(rng);
    double value;
    std::memcpy(&value, &pattern, sizeof(value));
    if (!std::isfinite(value)) continue;
    const double back = ReadBack(FormatDouble(value));
    ASSERT_EQ(std::memcmp(&back, &value, sizeof(value)), 0) << FormatDouble(value);
    ++checked;
  }
  for (double v : {std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::min(),
                   std::numeric_limits<double>::max(), -0.0}) {
    const double back = ReadBack(FormatDouble(v));
    EXPECT_EQ(std::memcmp(&back, &v, sizeof(v)), 0) << FormatDouble(v);
  }
}

}  // namespace
}  // namespace gyrocomp
