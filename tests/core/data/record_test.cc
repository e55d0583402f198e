#include "core/data/record.h"

#include <cmath>
#include <limits>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::IsOk;
using ::gyrocomp::testing::StatusIs;
using ::testing::HasSubstr;

Record MakeRecord() {
  Record r;
  r.name = "a.csv";
  r.t_s = {0.0, 1.0, 2.0, 3.0};
  r.bias_hz = {0.1, 0.2, 0.3, 0.4};
  r.intensity_v = {1.0, 1.1, 1.2, 1.3};
  return r;
}

TEST(MedianSamplePeriodTest, AGapDoesNotMoveIt) {
  EXPECT_EQ(MedianSamplePeriod(MakeRecord()), 1.0);
  Record gap;
  gap.t_s = {0.0, 0.5, 1.0, 1.5, 5.0, 5.5};  // mean spacing 1.1
  EXPECT_EQ(MedianSamplePeriod(gap), 0.5);
  Record two;
  two.t_s = {10.0, 10.25};
  EXPECT_EQ(MedianSamplePeriod(two), 0.25);
}

TEST(ValidateRecordTest, AcceptsValidRecord) {
  EXPECT_THAT(ValidateRecord(MakeRecord()), IsOk());
  Record r = MakeRecord();
  r.temperature_c = {20.0, 20.1, 20.2, 20.3};
  r.current_ma = {1.0, 1.0, 1.0, 1.0};
  EXPECT_THAT(ValidateRecord(r, 4), IsOk());
}

TEST(ValidateRecordTest, RejectsLengthMismatch) {
  Record r = MakeRecord();
  r.intensity_v.pop_back();
  EXPECT_THAT(ValidateRecord(r), StatusIs(absl::StatusCode::kInvalidArgument,
                                          HasSubstr("record 'a.csv': intensity_v has 3 samples")));
  r = MakeRecord();
  r.current_ma = {1.0};
  EXPECT_THAT(ValidateRecord(r),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("current_ma has 1")));
}

TEST(ValidateRecordTest, RejectsTooFewSamples) {
  EXPECT_THAT(
      ValidateRecord(MakeRecord(), 5),
      StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("4 samples, at least 5 required")));
}

TEST(ValidateRecordTest, NamesFirstNonFiniteSample) {
  Record r = MakeRecord();
  r.intensity_v[2] = std::nan("");
  r.t_s[3] = std::numeric_limits<double>::infinity();
  EXPECT_THAT(ValidateRecord(r), StatusIs(absl::StatusCode::kInvalidArgument,
                                          "record 'a.csv', sample 2: intensity_v is NaN"));
  r = MakeRecord();
  r.temperature_c = {1.0, 2.0, -std::numeric_limits<double>::infinity(), 4.0};
  EXPECT_THAT(ValidateRecord(r), StatusIs(absl::StatusCode::kInvalidArgument,
                                          "record 'a.csv', sample 2: temperature_c is -Inf"));
}

TEST(ValidateRecordTest, RejectsNonIncreasingTime) {
  Record r = MakeRecord();
  r.t_s[2] = 1.0;
  EXPECT_THAT(ValidateRecord(r), StatusIs(absl::StatusCode::kInvalidArgument,
                                          HasSubstr("record 'a.csv', sample 2: t_s 1 is not "
                                                    "greater than the previous sample's 1")));
  // Times that differ only in the 16th digit are still told apart.
  r = MakeRecord();
  r.t_s = {0.0, 1000000.0000000001, 1000000.0, 4.0e6};
  EXPECT_THAT(ValidateRecord(r), StatusIs(absl::StatusCode::kInvalidArgument,
                                          HasSubstr("t_s 1e+06 is not greater than the "
                                                    "previous sample's 1000000.0000000001")));
}

}  // namespace
}  // namespace gyrocomp
