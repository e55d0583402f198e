// Resolve, SetAlias compare-and-set, alias history and DeleteVersion.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "registry/model_registry.h"
#include "tests/registry/registry_test_util.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::testing {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

constexpr auto kNotFound = absl::StatusCode::kNotFound;
constexpr auto kInvalid = absl::StatusCode::kInvalidArgument;
constexpr auto kPrecondition = absl::StatusCode::kFailedPrecondition;

class AliasTest : public RegistryTest {
 protected:
  void SetUp() override {
    RegistryTest::SetUp();
    for (int i = 0; i < 3; ++i) ASSERT_EQ(Put("G1"), i + 1);
  }
  std::int64_t MustResolve(const std::string& selector) {
    auto v = registry_->Resolve("G1", selector);
    EXPECT_TRUE(v.ok()) << v.status();
    return v.ok() ? *v : -1;
  }
};

TEST_P(AliasTest, ResolvesNumbersLatestAndAliases) {
  EXPECT_EQ(MustResolve("2"), 2);
  EXPECT_EQ(MustResolve("0003"), 3);
  EXPECT_EQ(MustResolve("latest"), 3);
  ASSERT_THAT(registry_->SetAlias("G1", "production", 1, 0, "me"), IsOk());
  EXPECT_EQ(MustResolve("production"), 1);
}

TEST_P(AliasTest, ResolveNotFoundNamesWhatIsMissing) {
  EXPECT_THAT(registry_->Resolve("G1", "4"),
              StatusIs(kNotFound, HasSubstr("\"G1\" has no version 4")));
  EXPECT_THAT(registry_->Resolve("G1", "production"),
              StatusIs(kNotFound, HasSubstr("no alias \"production\"")));
  EXPECT_THAT(registry_->Resolve("G2", "latest"), StatusIs(kNotFound, HasSubstr("\"G2\"")));
  EXPECT_THAT(registry_->Resolve("G2", "1"), StatusIs(kNotFound, HasSubstr("\"G2\"")));
  EXPECT_THAT(registry_->Resolve("G2", "production"), StatusIs(kNotFound, HasSubstr("\"G2\"")));
}

TEST_P(AliasTest, ResolveRejectsMalformedSelectors) {
  EXPECT_THAT(registry_->Resolve("G1", ""), StatusIs(kInvalid));
  EXPECT_THAT(registry_->Resolve("G1", "0"), StatusIs(kInvalid));
  EXPECT_THAT(registry_->Resolve("G1", "99999999999999999999"),
              StatusIs(kInvalid, HasSubstr("out of range")));
  EXPECT_THAT(registry_->Resolve("G1", "-1"), StatusIs(kInvalid));
  EXPECT_THAT(registry_->Resolve("G1", "prod'; --"), StatusIs(kInvalid));
}

TEST_P(AliasTest, LatestSkipsDeletedVersionsAndEmptyGyroIsNotFound) {
  ASSERT_THAT(registry_->DeleteVersion("G1", 3), IsOk());
  EXPECT_EQ(MustResolve("latest"), 2);
  ASSERT_THAT(registry_->DeleteVersion("G1", 2), IsOk());
  ASSERT_THAT(registry_->DeleteVersion("G1", 1), IsOk());
  EXPECT_THAT(registry_->Resolve("G1", "latest"),
              StatusIs(kNotFound, HasSubstr("has no versions")));
}

TEST_P(AliasTest, CompareAndSetCreateMoveAndMismatch) {
  // expected 0: create only if absent.
  GYRO_ASSERT_OK_AND_ASSIGN(AliasEvent created, registry_->SetAlias("G1", "prod", 1, 0, "alice"));
  EXPECT_EQ(created.serial, "G1");
  EXPECT_EQ(created.alias, "prod");
  EXPECT_EQ(created.from_version, std::nullopt);
  EXPECT_EQ(created.to_version, 1);
  EXPECT_EQ(created.actor, "alice");
  EXPECT_THAT(registry_->SetAlias("G1", "prod", 2, 0, "bob"),
              StatusIs(kPrecondition, HasSubstr("points at version 1")));

  // Matching expectation moves it.
  GYRO_ASSERT_OK_AND_ASSIGN(AliasEvent moved, registry_->SetAlias("G1", "prod", 2, 1, "bob"));
  EXPECT_EQ(moved.from_version, 1);
  EXPECT_EQ(moved.to_version, 2);
  EXPECT_GT(moved.id, created.id);

  // A stale expectation fails and names the actual version.
  EXPECT_THAT(registry_->SetAlias("G1", "prod", 3, 1, "carol"),
              StatusIs(kPrecondition,
                       AllOf(HasSubstr("points at version 2"), HasSubstr("expected version 1"))));
  EXPECT_EQ(MustResolve("prod"), 2);

  // Expecting a version of an alias that does not exist fails too.
  EXPECT_THAT(registry_->SetAlias("G1", "candidate", 3, 2, "carol"),
              StatusIs(kPrecondition, HasSubstr("does not exist")));

  // No expectation: moves unconditionally.
  GYRO_ASSERT_OK_AND_ASSIGN(AliasEvent forced,
                            registry_->SetAlias("G1", "prod", 3, std::nullopt, "dave"));
  EXPECT_EQ(forced.from_version, 2);
  EXPECT_EQ(MustResolve("prod"), 3);
}

TEST_P(AliasTest, SetAliasValidatesTargetAndArguments) {
  EXPECT_THAT(registry_->SetAlias("G1", "prod", 9, std::nullopt, "me"),
              StatusIs(kNotFound, HasSubstr("has no version 9")));
  EXPECT_THAT(registry_->SetAlias("G9", "prod", 1, std::nullopt, "me"),
              StatusIs(kNotFound, HasSubstr("\"G9\"")));
  EXPECT_THAT(registry_->SetAlias("G1", "latest", 1, std::nullopt, "me"), StatusIs(kInvalid));
  EXPECT_THAT(registry_->SetAlias("G1", "7", 1, std::nullopt, "me"), StatusIs(kInvalid));
  EXPECT_THAT(registry_->SetAlias("G1", "prod", 0, std::nullopt, "me"), StatusIs(kInvalid));
  EXPECT_THAT(registry_->SetAlias("G1", "prod", 1, -1, "me"), StatusIs(kInvalid));
  GYRO_ASSERT_OK_AND_ASSIGN(auto history, registry_->AliasHistory("G1", ""));
  EXPECT_THAT(history, IsEmpty());  // failed calls record nothing
}

TEST_P(AliasTest, HistoryIsOldestFirstAndFiltersByAlias) {
  ASSERT_THAT(registry_->SetAlias("G1", "prod", 1, 0, "a"), IsOk());
  ASSERT_THAT(registry_->SetAlias("G1", "cand", 2, 0, "b"), IsOk());
  ASSERT_THAT(registry_->SetAlias("G1", "prod", 2, 1, "c"), IsOk());
  NewModelVersion v = MakeVersion("G1");
  v.set_alias = "cand";
  v.actor = "trainer";
  ASSERT_THAT(registry_->PutVersion(v), IsOk());                      // version 4
  ASSERT_THAT(registry_->SetAlias("G1", "prod", 1, 2, "d"), IsOk());  // back

  GYRO_ASSERT_OK_AND_ASSIGN(auto all, registry_->AliasHistory("G1", ""));
  ASSERT_EQ(all.size(), 5u);
  const std::vector<std::string> actors = {all[0].actor, all[1].actor, all[2].actor, all[3].actor,
                                           all[4].actor};
  EXPECT_EQ(actors, (std::vector<std::string>{"a", "b", "c", "trainer", "d"}));
  for (std::size_t i = 1; i < all.size(); ++i) {
    EXPECT_GT(all[i].id, all[i - 1].id);
    EXPECT_GE(all[i].at, all[i - 1].at);
  }
  EXPECT_EQ(all[3].alias, "cand");
  EXPECT_EQ(all[3].from_version, 2);
  EXPECT_EQ(all[3].to_version, 4);

  GYRO_ASSERT_OK_AND_ASSIGN(auto prod, registry_->AliasHistory("G1", "prod"));
  ASSERT_EQ(prod.size(), 3u);
  EXPECT_EQ(prod[0].from_version, std::nullopt);
  EXPECT_EQ(prod[0].to_version, 1);
  EXPECT_EQ(prod[1].from_version, 1);
  EXPECT_EQ(prod[1].to_version, 2);
  EXPECT_EQ(prod[2].from_version, 2);
  EXPECT_EQ(prod[2].to_version, 1);

  GYRO_ASSERT_OK_AND_ASSIGN(auto none, registry_->AliasHistory("G1", "never"));
  EXPECT_THAT(none, IsEmpty());
  EXPECT_THAT(registry_->AliasHistory("G9", ""), StatusIs(kNotFound));
  EXPECT_THAT(registry_->AliasHistory("G1", "9x"), StatusIs(kInvalid));

  GYRO_ASSERT_OK_AND_ASSIGN(auto aliases, registry_->ListAliases("G1"));
  ASSERT_EQ(aliases.size(), 2u);
  EXPECT_EQ(aliases[0].alias, "cand");
  EXPECT_EQ(aliases[0].version, 4);
  EXPECT_EQ(aliases[1].alias, "prod");
  EXPECT_EQ(aliases[1].version, 1);
  EXPECT_THAT(registry_->ListAliases("G9"), StatusIs(kNotFound));
}

TEST_P(AliasTest, DeleteRefusedWhileAliasedAllowedAfterwards) {
  ASSERT_THAT(registry_->SetAlias("G1", "prod", 2, 0, "me"), IsOk());
  ASSERT_THAT(registry_->SetAlias("G1", "cand", 2, 0, "me"), IsOk());
  EXPECT_THAT(registry_->DeleteVersion("G1", 2),
              StatusIs(kPrecondition, AllOf(HasSubstr("version 2"), HasSubstr("cand, prod"))));
  GYRO_ASSERT_OK_AND_ASSIGN(StoredModel still, registry_->GetVersion("G1", 2, false));
  EXPECT_EQ(still.info.version, 2);

  ASSERT_THAT(registry_->SetAlias("G1", "prod", 3, 2, "me"), IsOk());
  ASSERT_THAT(registry_->SetAlias("G1", "cand", 1, 2, "me"), IsOk());
  EXPECT_THAT(registry_->DeleteVersion("G1", 2), IsOk());
  EXPECT_THAT(registry_->GetVersion("G1", 2, false),
              StatusIs(kNotFound, HasSubstr("no version 2")));
  EXPECT_THAT(registry_->DeleteVersion("G1", 2), StatusIs(kNotFound, HasSubstr("no version 2")));
  EXPECT_THAT(registry_->DeleteVersion("G9", 1), StatusIs(kNotFound, HasSubstr("\"G9\"")));
  EXPECT_THAT(registry_->DeleteVersion("G1", 0), StatusIs(kInvalid));
  // The history of the deleted target survives.
  GYRO_ASSERT_OK_AND_ASSIGN(auto history, registry_->AliasHistory("G1", ""));
  EXPECT_EQ(history.size(), 4u);
  EXPECT_THAT(registry_->CheckIntegrity(), IsOk());
}

TEST_P(AliasTest, DeletedNumbersAreNeverReused) {
  ASSERT_THAT(registry_->DeleteVersion("G1", 3), IsOk());
  EXPECT_EQ(Put("G1"), 4);  // not 3 again, though 3 was the highest
  ASSERT_THAT(registry_->DeleteVersion("G1", 4), IsOk());
  ASSERT_THAT(registry_->DeleteVersion("G1", 2), IsOk());
  ASSERT_THAT(registry_->DeleteVersion("G1", 1), IsOk());
  EXPECT_EQ(Put("G1"), 5);
  GYRO_ASSERT_OK_AND_ASSIGN(Page<GyroInfo> gyros, registry_->ListGyros({}));
  ASSERT_EQ(gyros.items.size(), 1u);
  EXPECT_EQ(gyros.items[0].num_versions, 1);
  EXPECT_EQ(gyros.items[0].latest_version, 5);
}

GYRO_REGISTRY_SUITE(AliasTest);

}  // namespace
}  // namespace gyrocomp::testing
