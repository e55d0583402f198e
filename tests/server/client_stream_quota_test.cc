// ClientStreamQuota without a server: counting per client, the refusal's
// code and message, and every way a slot is given back.

#include "server/engine/client_stream_quota.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::IsOk;
using ::gyrocomp::testing::StatusIs;
using ::testing::AllOf;
using ::testing::HasSubstr;

TEST(ClientStreamQuotaTest, TheNextStreamOverTheLimitIsResourceExhausted) {
  ClientStreamQuota quota(2);
  GYRO_ASSERT_OK_AND_ASSIGN(ClientStreamQuota::Slot a1, quota.Acquire("token \"a\""));
  GYRO_ASSERT_OK_AND_ASSIGN(ClientStreamQuota::Slot a2, quota.Acquire("token \"a\""));
  EXPECT_EQ(quota.open("token \"a\""), 2);
  EXPECT_THAT(quota.Acquire("token \"a\""),
              StatusIs(absl::StatusCode::kResourceExhausted,
                       AllOf(HasSubstr("token \"a\""), HasSubstr("2 streams open"),
                             HasSubstr("max-streams-per-client = 2"))));
  // Another client has its own count.
  GYRO_ASSERT_OK_AND_ASSIGN(ClientStreamQuota::Slot b1, quota.Acquire("token \"b\""));
  EXPECT_THAT(quota.Acquire("token \"b\""), IsOk());  // a temporary: released at once
  EXPECT_EQ(quota.open("token \"b\""), 1);
  EXPECT_EQ(quota.open("token \"a\""), 2);
}

TEST(ClientStreamQuotaTest, ReleaseDestructionAndMoveGiveSlotsBack) {
  ClientStreamQuota quota(1);
  {
    GYRO_ASSERT_OK_AND_ASSIGN(ClientStreamQuota::Slot slot, quota.Acquire("c"));
    EXPECT_TRUE(slot.held());
    EXPECT_THAT(quota.Acquire("c"), StatusIs(absl::StatusCode::kResourceExhausted));
  }
  EXPECT_EQ(quota.open("c"), 0);  // destroyed

  GYRO_ASSERT_OK_AND_ASSIGN(ClientStreamQuota::Slot slot, quota.Acquire("c"));
  slot.Release();
  slot.Release();  // idempotent: must not free a slot it no longer holds
  EXPECT_FALSE(slot.held());
  EXPECT_EQ(quota.open("c"), 0);

  GYRO_ASSERT_OK_AND_ASSIGN(ClientStreamQuota::Slot first, quota.Acquire("c"));
  ClientStreamQuota::Slot moved = std::move(first);
  EXPECT_FALSE(first.held());  // NOLINT(bugprone-use-after-move): moved-from is empty
  EXPECT_EQ(quota.open("c"), 1);
  ClientStreamQuota::Slot assigned;
  assigned = std::move(moved);
  EXPECT_EQ(quota.open("c"), 1);
  assigned = ClientStreamQuota::Slot();  // gives the old one back
  EXPECT_EQ(quota.open("c"), 0);
}

TEST(ClientStreamQuotaTest, ConcurrentAcquiresNeverExceedTheLimit) {
  constexpr int kLimit = 5;
  ClientStreamQuota quota(kLimit);
  std::atomic<int> granted{0};
  std::atomic<int> most{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 2000; ++i) {
        absl::StatusOr<ClientStreamQuota::Slot> slot = quota.Acquire("same");
        if (!slot.ok()) continue;
        const int now = ++granted;
        int seen = most.load();
        while (now > seen && !most.compare_exchange_weak(seen, now)) {
        }
        --granted;
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_LE(most.load(), kLimit);
  EXPECT_GE(most.load(), 1);
  EXPECT_EQ(quota.open("same"), 0);
}

}  // namespace
}  // namespace gyrocomp
