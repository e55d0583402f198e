#include "core/live/evaluate.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "sim/fixtures/models.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using testing::StatusIs;

TEST(EvaluateTest, RecordAtAnotherSamplePeriodIsRejected) {
  const Model model = testing::RandomModel({5}, 1, 2);  // trained at 1 s
  Record slow = testing::SmoothRecord(300);
  slow.name = "slow.csv";
  for (double& t : slow.t_s) t *= 2.0;
  EXPECT_THAT(EvaluateModel(model, {slow}),
              StatusIs(absl::StatusCode::kInvalidArgument,
                       AllOf(HasSubstr("record 'slow.csv'"), HasSubstr("sample period 2 s"),
                             HasSubstr("trained at 1 s"))));
}

TEST(EvaluateTest, DroppedSamplesDoNotMoveThePeriod) {
  const Model model = testing::RandomModel({5}, 1, 2);
  Record r = testing::SmoothRecord(300);
  for (std::size_t t = 100; t < r.size(); ++t) r.t_s[t] += 1.0;  // one sample missing
  auto e = EvaluateModel(model, {r});
  ASSERT_TRUE(e.ok()) << e.status();
  EXPECT_EQ(e->records.size(), 1u);
}

}  // namespace
}  // namespace gyrocomp
