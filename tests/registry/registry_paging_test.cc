// Keyset paging of ListGyros and ListModels.

#include <cstdint>
#include <string>
#include <vector>

#include "absl/strings/str_format.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "registry/model_registry.h"
#include "tests/registry/registry_test_util.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::testing {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;

constexpr auto kInvalid = absl::StatusCode::kInvalidArgument;

TEST_P(RegistryTest, ListGyrosWalksAllPagesInSerialOrder) {
  std::vector<std::string> expected;
  for (int i = 0; i < 23; ++i) {
    // Inserted out of order; listed in byte order.
    const std::string serial = absl::StrFormat("G-%03d", (i * 7) % 23);
    ASSERT_GT(Put(serial), 0);
    if (i % 5 == 0) {
      ASSERT_GT(Put(serial), 0);  // some have two versions
    }
  }
  for (int i = 0; i < 23; ++i) expected.push_back(absl::StrFormat("G-%03d", i));

  std::vector<std::string> seen;
  std::vector<std::size_t> page_sizes;
  PageRequest request{5, ""};
  for (int pages = 0; pages < 10; ++pages) {
    GYRO_ASSERT_OK_AND_ASSIGN(Page<GyroInfo> page, registry_->ListGyros(request));
    page_sizes.push_back(page.items.size());
    for (const GyroInfo& g : page.items) {
      seen.push_back(g.serial);
      EXPECT_EQ(g.latest_version, g.num_versions);
    }
    if (page.next_page_token.empty()) break;
    request.page_token = page.next_page_token;
  }
  EXPECT_EQ(seen, expected);
  EXPECT_THAT(page_sizes, ElementsAre(5, 5, 5, 5, 3));
}

TEST_P(RegistryTest, ExactlyFullLastPageHasNoNextToken) {
  for (int i = 0; i < 4; ++i) ASSERT_GT(Put(absl::StrFormat("S%d", i)), 0);
  GYRO_ASSERT_OK_AND_ASSIGN(Page<GyroInfo> first, registry_->ListGyros({2, ""}));
  ASSERT_FALSE(first.next_page_token.empty());
  GYRO_ASSERT_OK_AND_ASSIGN(Page<GyroInfo> second,
                            registry_->ListGyros({2, first.next_page_token}));
  EXPECT_EQ(second.items.size(), 2u);
  EXPECT_THAT(second.next_page_token, IsEmpty());
  GYRO_ASSERT_OK_AND_ASSIGN(Page<GyroInfo> all, registry_->ListGyros({}));
  EXPECT_EQ(all.items.size(), 4u);
  EXPECT_THAT(all.next_page_token, IsEmpty());
}

TEST_P(RegistryTest, ListModelsNewestFirstAcrossPagesAndSkipsDeleted) {
  for (int i = 0; i < 12; ++i) ASSERT_EQ(Put("G1"), i + 1);
  ASSERT_GT(Put("G2"), 0);  // another gyro must not leak into G1's listing
  ASSERT_THAT(registry_->DeleteVersion("G1", 8), IsOk());

  std::vector<std::int64_t> versions;
  PageRequest request{4, ""};
  int pages = 0;
  for (; pages < 10; ++pages) {
    GYRO_ASSERT_OK_AND_ASSIGN(Page<ModelVersionInfo> page, registry_->ListModels("G1", request));
    for (const ModelVersionInfo& m : page.items) {
      EXPECT_EQ(m.serial, "G1");
      versions.push_back(m.version);
    }
    if (page.next_page_token.empty()) break;
    request.page_token = page.next_page_token;
  }
  EXPECT_EQ(pages, 2);  // 11 versions in pages of 4: 4 + 4 + 3
  EXPECT_EQ(versions, (std::vector<std::int64_t>{12, 11, 10, 9, 7, 6, 5, 4, 3, 2, 1}));
}

TEST_P(RegistryTest, ListModelsOfUnknownOrEmptyGyro) {
  EXPECT_THAT(registry_->ListModels("NOPE", {}), StatusIs(absl::StatusCode::kNotFound));
  ASSERT_EQ(Put("G1"), 1);
  ASSERT_THAT(registry_->DeleteVersion("G1", 1), IsOk());
  GYRO_ASSERT_OK_AND_ASSIGN(Page<ModelVersionInfo> page, registry_->ListModels("G1", {}));
  EXPECT_THAT(page.items, IsEmpty());
  EXPECT_THAT(page.next_page_token, IsEmpty());
}

TEST_P(RegistryTest, BadPageTokensAndSizesAreInvalidArgument) {
  for (int i = 0; i < 3; ++i) ASSERT_EQ(Put("G1"), i + 1);
  ASSERT_EQ(Put("G2"), 1);
  EXPECT_THAT(registry_->ListGyros({0, "garbage!"}), StatusIs(kInvalid));
  EXPECT_THAT(registry_->ListModels("G1", {0, "garbage!"}), StatusIs(kInvalid));
  EXPECT_THAT(registry_->ListGyros({-1, ""}), StatusIs(kInvalid));
  EXPECT_THAT(registry_->ListModels("G1", {-5, ""}), StatusIs(kInvalid));

  GYRO_ASSERT_OK_AND_ASSIGN(Page<ModelVersionInfo> g1, registry_->ListModels("G1", {1, ""}));
  ASSERT_FALSE(g1.next_page_token.empty());
  // A token of G1's listing is not valid for G2's or for the gyro listing.
  EXPECT_THAT(registry_->ListModels("G2", {1, g1.next_page_token}), StatusIs(kInvalid));
  EXPECT_THAT(registry_->ListGyros({1, g1.next_page_token}), StatusIs(kInvalid));
  // A token with a character flipped no longer decodes as a token.
  std::string tampered = g1.next_page_token;
  tampered[0] = tampered[0] == 'A' ? 'B' : 'A';
  EXPECT_THAT(registry_->ListModels("G1", {1, tampered}), StatusIs(kInvalid));
}

}  // namespace
}  // namespace gyrocomp::testing
