#include "core/live/record_cursor.h"

#include <cmath>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using testing::IsOk;
using testing::StatusIs;

struct Columns {
  std::vector<double> t_s, bias_hz, intensity_v;
  BatchView View(std::uint32_t record) const {
    BatchView v;
    v.record_index = record;
    v.t_s = t_s;
    v.bias_hz = bias_hz;
    v.intensity_v = intensity_v;
    return v;
  }
};

Columns Spaced(double t0, double period, int n) {
  Columns c;
  for (int k = 0; k < n; ++k) {
    c.t_s.push_back(t0 + period * k);
    c.bias_hz.push_back(0.0);
    c.intensity_v.push_back(2.0);
  }
  return c;
}

PeriodCheck OneSecond(bool allow = false) {
  PeriodCheck p;
  p.model_period_s = 1.0;
  p.allow_mismatch = allow;
  p.model_label = "model DILAG-1001 version 3";
  return p;
}

TEST(RecordCursorTest, RefusesAnotherPeriodNamingBoth) {
  RecordCursor cursor(OneSecond());
  const Columns fast = Spaced(0.0, 0.1, 20);
  EXPECT_THAT(cursor.Accept(fast.View(0), nullptr),
              StatusIs(absl::StatusCode::kFailedPrecondition,
                       AllOf(HasSubstr("record 0, sample 5"), HasSubstr("sample period 0.1 s"),
                             HasSubstr("1 s of model DILAG-1001 version 3"),
                             HasSubstr("allow_period_mismatch"))));
  EXPECT_EQ(cursor.num_records(), 0);  // nothing consumed
}

TEST(RecordCursorTest, PeriodIsCheckedWhateverTheBatchSplit) {
  RecordCursor cursor(OneSecond());
  const Columns fast = Spaced(0.0, 0.1, 3);
  EXPECT_THAT(cursor.Accept(fast.View(0), nullptr), IsOk());
  EXPECT_THAT(cursor.Accept(Spaced(0.3, 0.1, 2).View(0), nullptr), IsOk());
  EXPECT_THAT(cursor.Accept(Spaced(0.5, 0.1, 2).View(0), nullptr),
              StatusIs(absl::StatusCode::kFailedPrecondition, HasSubstr("sample 5")));
}

TEST(RecordCursorTest, AllowMismatchAcceptsAndAGapIsNotAMismatch) {
  RecordCursor allowed(OneSecond(true));
  EXPECT_THAT(allowed.Accept(Spaced(0.0, 0.1, 20).View(0), nullptr), IsOk());
  RecordCursor cursor(OneSecond());
  Columns c = Spaced(0.0, 1.0, 20);
  for (std::size_t k = 3; k < c.t_s.size(); ++k) c.t_s[k] += 600.0;  // one gap among the first
  EXPECT_THAT(cursor.Accept(c.View(0), nullptr), IsOk());
}

TEST(RecordCursorTest, ARateChangeMidRecordIsRefused) {
  RecordCursor cursor(OneSecond());
  EXPECT_THAT(cursor.Accept(Spaced(0.0, 1.0, 100).View(0), nullptr), IsOk());
  EXPECT_THAT(cursor.Accept(Spaced(100.0, 0.1, 10).View(0), nullptr),
              StatusIs(absl::StatusCode::kFailedPrecondition,
                       AllOf(HasSubstr("sample 101"), HasSubstr("changed mid-record"))));
  // A slower rate is a run of gaps for the live path to bridge.
  EXPECT_THAT(cursor.Accept(Spaced(100.0, 2.0, 10).View(0), nullptr), IsOk());
}

TEST(RecordCursorTest, OneSetOfMessages) {
  RecordCursor cursor;
  Columns c = Spaced(0.0, 1.0, 10);
  c.intensity_v[7] = std::nan("");
  BatchView v = c.View(0);
  v.record_name = "bench-7";
  EXPECT_THAT(cursor.Accept(v, nullptr),
              StatusIs(absl::StatusCode::kInvalidArgument,
                       AllOf(HasSubstr("record 0 (\"bench-7\")"), HasSubstr("sample 7"),
                             HasSubstr("intensity_v is NaN"))));
  c = Spaced(0.0, 1.0, 10);
  c.bias_hz.pop_back();
  EXPECT_THAT(cursor.Accept(c.View(0), nullptr),
              StatusIs(absl::StatusCode::kInvalidArgument,
                       HasSubstr("bias_hz has 9 values but t_s has 10")));
  EXPECT_THAT(cursor.Accept(Spaced(0.0, 1.0, 10).View(2), nullptr),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("record_index 2")));
}

}  // namespace
}  // namespace gyrocomp
