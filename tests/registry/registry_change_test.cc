#include "registry/registry_change.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "registry/postgres_registry.h"
#include "registry/registry_factory.h"
#include "tests/registry/registry_test_util.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::testing {
namespace {

using Kind = RegistryChange::Kind;

TEST(RegistryChangeTest, RoundTripsEveryKind) {
  const RegistryChange changes[] = {
      {Kind::kVersionAdded, "G4-0001", "", 7},
      {Kind::kAliasMoved, "';%_\\\"", "a--b.c", 1},
      {Kind::kVersionDeleted, "X", "", 9223372036854775807},
  };
  for (const RegistryChange& c : changes) {
    SCOPED_TRACE(EncodeRegistryChange(c));
    EXPECT_THAT(DecodeRegistryChange(EncodeRegistryChange(c)), IsOkAndHolds(c));
  }
  EXPECT_EQ(EncodeRegistryChange(changes[1]), "alias ';%_\\\" a--b.c 1");
}

TEST(RegistryChangeTest, MalformedPayloadsAreInvalidArgument) {
  for (const char* bad : {"", "put", "put G1", "put G1 0", "put G1 x", "alias G1 7",
                          "alias G1 latest 3", "move G1 3", "put G1 3 extra", "delete  3"}) {
    SCOPED_TRACE(bad);
    EXPECT_THAT(DecodeRegistryChange(bad), StatusIs(absl::StatusCode::kInvalidArgument));
  }
}

TEST(RegistryFactoryTest, RoutesByLocationAndRedactsPasswords) {
  EXPECT_TRUE(IsPostgresLocation("postgresql://h/db"));
  EXPECT_TRUE(IsPostgresLocation("postgres://h/db"));
  EXPECT_FALSE(IsPostgresLocation("./var/registry.db"));
  EXPECT_FALSE(IsPostgresLocation("postgresql.db"));
  EXPECT_EQ(RedactRegistryLocation("postgresql://gyro:s3cret@db:5432/reg"),
            "postgresql://gyro:***@db:5432/reg");
  EXPECT_EQ(RedactRegistryLocation("postgresql://gyro@db/reg"), "postgresql://gyro@db/reg");
  EXPECT_EQ(RedactRegistryLocation("/srv/registry.db"), "/srv/registry.db");
  EXPECT_THAT(OpenRegistry(""), StatusIs(absl::StatusCode::kInvalidArgument));
  ScratchDir dir;
  GYRO_ASSERT_OK_AND_ASSIGN(auto sqlite, OpenRegistry(dir.File("r.db")));
  EXPECT_THAT(sqlite->Watch(nullptr), StatusIs(absl::StatusCode::kUnimplemented));
}

}  // namespace
}  // namespace gyrocomp::testing
