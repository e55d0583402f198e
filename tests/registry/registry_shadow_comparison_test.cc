// Shadow comparisons: AddShadowComparison adds (also from several
// registry instances at once, as replicas do) and ListShadowComparisons
// reads the sums back, on both backends.

#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "registry/model_registry.h"
#include "tests/registry/registry_test_util.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::testing {
namespace {

using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::SizeIs;

constexpr auto kNotFound = absl::StatusCode::kNotFound;
constexpr auto kInvalid = absl::StatusCode::kInvalidArgument;

ShadowComparison Delta(std::int64_t primary, std::int64_t shadow, double scale) {
  ShadowComparison d;
  d.serial = "G1";
  d.primary_version = primary;
  d.shadow_version = shadow;
  d.sample_period_s = 0.5;
  d.sums.samples = 10;
  d.sums.primary = {.sum = 1.5 * scale, .sum_sq = 0.25 * scale, .flagged = 2, .allan = {}};
  d.sums.shadow = {.sum = 0.1 * scale, .sum_sq = 0.125 * scale, .flagged = 1, .allan = {}};
  d.sums.primary.allan.num_diffs[0] = 9;
  d.sums.shadow.allan.num_diffs[0] = 9;
  d.sums.primary.allan.sum_sq_diff[0] = 0.75 * scale;
  d.sums.shadow.allan.sum_sq_diff[0] = 0.0625 * scale;
  d.sums.primary.allan.num_diffs[2] = 1;
  d.sums.shadow.allan.num_diffs[2] = 1;
  d.sums.primary.allan.sum_sq_diff[2] = 0.5 * scale;
  d.sums.shadow.allan.sum_sq_diff[2] = 0.25 * scale;
  return d;
}

class ShadowComparisonTest : public RegistryTest {
 protected:
  void SetUp() override {
    RegistryTest::SetUp();
    ASSERT_EQ(Put("G1"), 1);
    ASSERT_EQ(Put("G1"), 2);
  }
};

TEST_P(ShadowComparisonTest, NoneUntilAdded) {
  GYRO_ASSERT_OK_AND_ASSIGN(auto list, registry_->ListShadowComparisons("G1"));
  EXPECT_THAT(list, IsEmpty());
}

TEST_P(ShadowComparisonTest, AdditionsAddEveryColumn) {
  ASSERT_THAT(registry_->AddShadowComparison(Delta(1, 2, 1.0)), IsOk());
  ASSERT_THAT(registry_->AddShadowComparison(Delta(1, 2, 2.0)), IsOk());
  ASSERT_THAT(registry_->AddShadowComparison(Delta(2, 1, 1.0)), IsOk());
  GYRO_ASSERT_OK_AND_ASSIGN(auto list, registry_->ListShadowComparisons("G1"));
  ASSERT_THAT(list, SizeIs(2));
  const ShadowComparison& c = list[0];
  EXPECT_EQ(c.serial, "G1");
  EXPECT_EQ(c.primary_version, 1);
  EXPECT_EQ(c.shadow_version, 2);
  EXPECT_EQ(c.sample_period_s, 0.5);
  EXPECT_EQ(c.sums.samples, 20);
  EXPECT_EQ(c.sums.primary.sum, 4.5);
  EXPECT_EQ(c.sums.primary.sum_sq, 0.75);
  EXPECT_EQ(c.sums.primary.flagged, 4);
  EXPECT_EQ(c.sums.shadow.sum, 0.1 + 0.2);
  EXPECT_EQ(c.sums.shadow.sum_sq, 0.375);
  EXPECT_EQ(c.sums.shadow.flagged, 2);
  EXPECT_EQ(c.sums.primary.allan.num_diffs[0], 18);
  EXPECT_EQ(c.sums.shadow.allan.num_diffs[0], 18);
  EXPECT_EQ(c.sums.primary.allan.sum_sq_diff[0], 2.25);
  EXPECT_EQ(c.sums.shadow.allan.sum_sq_diff[0], 0.1875);
  EXPECT_EQ(c.sums.primary.allan.num_diffs[1], 0);
  EXPECT_EQ(c.sums.primary.allan.num_diffs[2], 2);
  EXPECT_EQ(c.sums.shadow.allan.sum_sq_diff[2], 0.75);
  EXPECT_GT(c.updated_at, absl::UnixEpoch());
  EXPECT_EQ(list[1].primary_version, 2);
  EXPECT_EQ(list[1].sums.samples, 10);
  EXPECT_EQ(store_.CountRows("shadow_comparison_allan"), 4);
}

// Two instances on one store (two replicas) adding at once: every addition
// counts.
TEST_P(ShadowComparisonTest, ConcurrentInstancesAllCount) {
  GYRO_ASSERT_OK_AND_ASSIGN(std::unique_ptr<ModelRegistry> other, store_.Open());
  constexpr int kPerThread = 20;
  auto add = [](ModelRegistry* r) {
    for (int i = 0; i < kPerThread; ++i) {
      EXPECT_THAT(r->AddShadowComparison(Delta(1, 2, 1.0)), IsOk());
    }
  };
  std::thread a(add, registry_.get());
  std::thread b(add, other.get());
  a.join();
  b.join();
  GYRO_ASSERT_OK_AND_ASSIGN(auto list, registry_->ListShadowComparisons("G1"));
  ASSERT_THAT(list, SizeIs(1));
  EXPECT_EQ(list[0].sums.samples, 2 * kPerThread * 10);
  EXPECT_EQ(list[0].sums.primary.flagged, 2 * kPerThread * 2);
  EXPECT_EQ(list[0].sums.primary.allan.num_diffs[0], 2 * kPerThread * 9);
}

TEST_P(ShadowComparisonTest, BadArgumentsWriteNothing) {
  ShadowComparison same = Delta(1, 1, 1.0);
  EXPECT_THAT(registry_->AddShadowComparison(same), StatusIs(kInvalid, HasSubstr("primary")));
  ShadowComparison zero = Delta(0, 1, 1.0);
  EXPECT_THAT(registry_->AddShadowComparison(zero), StatusIs(kInvalid));
  ShadowComparison period = Delta(1, 2, 1.0);
  period.sample_period_s = 0.0;
  EXPECT_THAT(registry_->AddShadowComparison(period),
              StatusIs(kInvalid, HasSubstr("sample_period_s")));
  ShadowComparison negative = Delta(1, 2, 1.0);
  negative.sums.shadow.flagged = -1;
  EXPECT_THAT(registry_->AddShadowComparison(negative), StatusIs(kInvalid));
  ShadowComparison unknown = Delta(1, 2, 1.0);
  unknown.serial = "G9";
  EXPECT_THAT(registry_->AddShadowComparison(unknown), StatusIs(kNotFound, HasSubstr("\"G9\"")));
  EXPECT_THAT(registry_->ListShadowComparisons("G9"), StatusIs(kNotFound));
  EXPECT_THAT(registry_->ListShadowComparisons("bad serial"), StatusIs(kInvalid));
  EXPECT_EQ(store_.CountRows("shadow_comparisons"), 0);
}

GYRO_REGISTRY_SUITE(ShadowComparisonTest);

}  // namespace
}  // namespace gyrocomp::testing
