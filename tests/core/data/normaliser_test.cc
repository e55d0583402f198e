#include "core/data/normaliser.h"

#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::StatusIs;
using ::testing::HasSubstr;

Record MakeRecord(std::vector<double> bias_hz, std::vector<double> intensity_v) {
  Record r;
  for (std::size_t i = 0; i < bias_hz.size(); ++i) r.t_s.push_back(i);
  r.bias_hz = std::move(bias_hz);
  r.intensity_v = std::move(intensity_v);
  return r;
}

TEST(NormaliserTest, FitsMinMaxOverAllRecords) {
  const std::vector<Record> records = {MakeRecord({1.0, 3.0}, {5.0, 4.0}), MakeRecord({}, {}),
                                       MakeRecord({-1.0, 2.0, 0.0}, {6.0, 4.5, 5.0})};
  GYRO_ASSERT_OK_AND_ASSIGN(Normaliser n, Normaliser::Fit(records));
  EXPECT_EQ(n.bias_min_hz, -1.0);
  EXPECT_EQ(n.bias_max_hz, 3.0);
  EXPECT_EQ(n.intensity_min_v, 4.0);
  EXPECT_EQ(n.intensity_max_v, 6.0);
  EXPECT_EQ(n.bias_span_hz(), 4.0);
  EXPECT_EQ(n.NormaliseBias(-1.0), 0.0);
  EXPECT_EQ(n.NormaliseBias(3.0), 1.0);
  EXPECT_EQ(n.NormaliseBias(0.0), 0.25);
  EXPECT_EQ(n.NormaliseIntensity(5.0), 0.5);
  EXPECT_EQ(n.NormaliseIntensity(8.0), 2.0);  // outside the range is allowed
}

TEST(NormaliserTest, RejectsNoSamples) {
  EXPECT_THAT(Normaliser::Fit({}),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("no samples")));
  EXPECT_THAT(Normaliser::Fit({MakeRecord({}, {})}), StatusIs(absl::StatusCode::kInvalidArgument));
}

TEST(NormaliserTest, RejectsZeroSpan) {
  EXPECT_THAT(Normaliser::Fit({MakeRecord({2.0, 2.0}, {1.0, 3.0}), MakeRecord({2.0}, {2.0})}),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("bias_hz is constant")));
  EXPECT_THAT(Normaliser::Fit({MakeRecord({1.0, 2.0}, {3.0, 3.0})}),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("intensity_v is constant")));
}

}  // namespace
}  // namespace gyrocomp
