#include "server/engine/resolution_cache.h"

#include "absl/strings/str_cat.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "server/engine/model_cache.h"

namespace gyrocomp::testing {
namespace {

using Kind = RegistryChange::Kind;

class ResolutionCacheTest : public ::testing::Test {
 protected:
  ModelCache models_{nullptr, 4};  // only Erase() is used here
  ResolutionCache cache_{&models_, 8};
};

TEST_F(ResolutionCacheTest, CachesNothingWhileTheFeedIsDown) {
  auto lookup = cache_.Find("G1", "production");
  cache_.Insert("G1", "production", 3, lookup.generation);
  EXPECT_FALSE(cache_.Find("G1", "production").version.has_value());
  EXPECT_FALSE(cache_.live());
}

TEST_F(ResolutionCacheTest, CachesWhileLiveAndDropsTheSerialOnChange) {
  cache_.OnFeedState(true);
  auto a = cache_.Find("G1", "production");
  cache_.Insert("G1", "production", 3, a.generation);
  auto b = cache_.Find("G2", "production");
  cache_.Insert("G2", "production", 5, b.generation);
  EXPECT_EQ(cache_.Find("G1", "production").version, 3);
  cache_.OnChange({Kind::kAliasMoved, "G1", "production", 4});
  EXPECT_FALSE(cache_.Find("G1", "production").version.has_value());
  EXPECT_EQ(cache_.Find("G2", "production").version, 5);  // other serial kept
}

// A resolution read before a change arrived must not be cached after it.
TEST_F(ResolutionCacheTest, StaleInsertAfterAChangeIsIgnored) {
  cache_.OnFeedState(true);
  auto before = cache_.Find("G1", "latest");
  cache_.OnChange({Kind::kVersionAdded, "G1", "", 8});
  cache_.Insert("G1", "latest", 7, before.generation);
  EXPECT_FALSE(cache_.Find("G1", "latest").version.has_value());
}

TEST_F(ResolutionCacheTest, LosingTheFeedEmptiesAndDisablesTheCache) {
  cache_.OnFeedState(true);
  auto a = cache_.Find("G1", "7");
  cache_.Insert("G1", "7", 7, a.generation);
  cache_.OnFeedState(false);
  EXPECT_FALSE(cache_.Find("G1", "7").version.has_value());
  cache_.OnFeedState(true);  // reconnected: starts empty
  EXPECT_FALSE(cache_.Find("G1", "7").version.has_value());
}

TEST_F(ResolutionCacheTest, FullCacheStartsOver) {
  cache_.OnFeedState(true);
  for (int i = 0; i < 9; ++i) {
    const std::string serial = absl::StrCat("G", i);
    auto l = cache_.Find(serial, "latest");
    cache_.Insert(serial, "latest", i + 1, l.generation);
  }
  EXPECT_FALSE(cache_.Find("G0", "latest").version.has_value());
  EXPECT_EQ(cache_.Find("G8", "latest").version, 9);
}

}  // namespace
}  // namespace gyrocomp::testing
