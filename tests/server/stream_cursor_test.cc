#include "server/engine/stream_cursor.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "server/engine/record_assembler.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::IsOk;
using ::gyrocomp::testing::StatusIs;
using ::testing::AllOf;
using ::testing::HasSubstr;

struct Columns {
  std::vector<double> t, b, i;
  SampleBatchView View(std::uint32_t record, const char* name = "") const {
    SampleBatchView v;
    v.record_index = record;
    v.record_name = name;
    v.t_s = t;
    v.bias_hz = b;
    v.intensity_v = i;
    return v;
  }
};

Columns Make(double t0, int n) {
  Columns c;
  for (int k = 0; k < n; ++k) {
    c.t.push_back(t0 + k);
    c.b.push_back(0.1 * k);
    c.i.push_back(2.0 + 0.01 * k);
  }
  return c;
}

TEST(StreamCursorTest, TracksRecordsAndSamples) {
  StreamCursor cursor(StreamLimits{}, true);
  StreamCursor::Step step;
  const Columns a = Make(0, 5), b = Make(5, 3), c = Make(0, 4);
  ASSERT_THAT(cursor.Accept(a.View(0, "run-a"), &step), IsOk());
  EXPECT_TRUE(step.starts_record);
  ASSERT_THAT(cursor.Accept(b.View(0), &step), IsOk());
  EXPECT_FALSE(step.starts_record);
  EXPECT_EQ(step.first_sample, 5);
  ASSERT_THAT(cursor.Accept(c.View(1), &step), IsOk());  // new record: time restarts
  EXPECT_TRUE(step.starts_record);
  EXPECT_EQ(cursor.num_records(), 2);
  EXPECT_EQ(cursor.total_samples(), 12);
  EXPECT_EQ(cursor.record_samples(), 4);
}

TEST(StreamCursorTest, NamesRecordAndSampleInErrors) {
  StreamCursor cursor(StreamLimits{}, true);
  Columns a = Make(0, 5);
  ASSERT_THAT(cursor.Accept(a.View(0, "bench-7"), nullptr), IsOk());
  Columns nan = Make(5, 4);
  nan.i[2] = std::nan("");
  EXPECT_THAT(cursor.Accept(nan.View(0), nullptr),
              StatusIs(absl::StatusCode::kInvalidArgument,
                       AllOf(HasSubstr("record 0 (\"bench-7\")"), HasSubstr("sample 7"),
                             HasSubstr("intensity_v is NaN"))));
  // The failed batch left the cursor where it was.
  EXPECT_EQ(cursor.total_samples(), 5);
  Columns back = Make(4, 2);  // t_s 4 after 4
  EXPECT_THAT(cursor.Accept(back.View(0), nullptr),
              StatusIs(absl::StatusCode::kInvalidArgument,
                       AllOf(HasSubstr("sample 5"), HasSubstr("does not increase"))));
  Columns ragged = Make(5, 3);
  ragged.b.pop_back();
  EXPECT_THAT(cursor.Accept(ragged.View(0), nullptr),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("bias_hz has 2 values")));
  Columns empty;
  EXPECT_THAT(cursor.Accept(empty.View(1), nullptr),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("empty record")));
  EXPECT_THAT(cursor.Accept(Make(0, 2).View(3), nullptr),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("record_index 3")));
  Columns inf = Make(0, 2);
  inf.t[1] = INFINITY;
  EXPECT_THAT(cursor.Accept(inf.View(1), nullptr),
              StatusIs(absl::StatusCode::kInvalidArgument,
                       AllOf(HasSubstr("record 1"), HasSubstr("sample 1: t_s is infinite"))));
}

TEST(StreamCursorTest, Limits) {
  StreamLimits limits;
  limits.max_batch_samples = 4;
  limits.max_records = 2;
  limits.max_samples = 6;
  StreamCursor cursor(limits, true);
  EXPECT_THAT(cursor.Accept(Make(0, 5).View(0), nullptr),
              StatusIs(absl::StatusCode::kResourceExhausted, HasSubstr("per batch")));
  ASSERT_THAT(cursor.Accept(Make(0, 4).View(0), nullptr), IsOk());
  ASSERT_THAT(cursor.Accept(Make(0, 2).View(1), nullptr), IsOk());
  EXPECT_THAT(cursor.Accept(Make(0, 1).View(2), nullptr),
              StatusIs(absl::StatusCode::kResourceExhausted, HasSubstr("records")));
  EXPECT_THAT(cursor.Accept(Make(2, 1).View(1), nullptr),
              StatusIs(absl::StatusCode::kResourceExhausted, HasSubstr("6 samples in one call")));
  // Compensate streams do not count the total.
  StreamCursor unlimited(limits, false);
  for (int k = 0; k < 5; ++k) {
    ASSERT_THAT(unlimited.Accept(Make(4.0 * k, 4).View(0), nullptr), IsOk());
  }
}

TEST(RecordAssemblerTest, BuildsRecordsAndChecksTheirLength) {
  RecordAssembler assembler(StreamLimits{});
  ASSERT_THAT(assembler.Add(Make(0, 3).View(0, "a")), IsOk());
  ASSERT_THAT(assembler.Add(Make(3, 2).View(0)), IsOk());
  ASSERT_THAT(assembler.Add(Make(0, 2).View(1)), IsOk());
  RecordAssembler copy = assembler;
  EXPECT_THAT(std::move(copy).Finish(3),
              StatusIs(absl::StatusCode::kInvalidArgument,
                       AllOf(HasSubstr("record 1"), HasSubstr("2 samples"))));
  GYRO_ASSERT_OK_AND_ASSIGN(std::vector<Record> records, std::move(assembler).Finish(2));
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0].name, "a");
  EXPECT_EQ(records[1].name, "record 1");
  EXPECT_EQ(records[0].t_s, (std::vector<double>{0, 1, 2, 3, 4}));
  EXPECT_THAT(RecordAssembler(StreamLimits{}).Finish(1),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("no records")));
}

TEST(RecordAssemblerTest, OptionalChannelMustNotStopMidRecord) {
  RecordAssembler assembler(StreamLimits{});
  Columns a = Make(0, 3);
  std::vector<double> temperature = {20, 20.1, 20.2};
  SampleBatchView view = a.View(0);
  view.temperature_c = temperature;
  ASSERT_THAT(assembler.Add(view), IsOk());
  EXPECT_THAT(assembler.Add(Make(3, 3).View(0)),
              StatusIs(absl::StatusCode::kInvalidArgument,
                       AllOf(HasSubstr("sample 3"), HasSubstr("temperature_c stops"))));
}

}  // namespace
}  // namespace gyrocomp
