#include "server/rpc/auth.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::IsOk;
using ::gyrocomp::testing::StatusIs;
using ::testing::HasSubstr;

TEST(AuthTest, ParsesTokensFile) {
  GYRO_ASSERT_OK_AND_ASSIGN(
      Authorizer auth,
      Authorizer::FromTokensText("# comment\n\n  tok-station-0123456789 station bench-1\n"
                                 "tok-admin-0123456789abc\tadmin  root\n",
                                 "tokens"));
  EXPECT_FALSE(auth.open());
  EXPECT_EQ(auth.num_tokens(), 2u);
  GYRO_ASSERT_OK_AND_ASSIGN(
      Caller c, auth.Check(std::string("Bearer tok-station-0123456789"), Permission::kTrain));
  EXPECT_EQ(c.name, "bench-1");
  EXPECT_EQ(c.role, Role::kStation);
}

TEST(AuthTest, RejectsMalformedFiles) {
  EXPECT_THAT(Authorizer::FromTokensText("tok-0123456789abcdef station\n", "t"),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("t:1")));
  EXPECT_THAT(
      Authorizer::FromTokensText("\nshort admin a\n", "t"),
      StatusIs(absl::StatusCode::kInvalidArgument, AllOf(HasSubstr("t:2"), HasSubstr("shorter"))));
  EXPECT_THAT(Authorizer::FromTokensText("tok-0123456789abcdef root a\n", "t"),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("unknown role")));
  EXPECT_THAT(Authorizer::FromTokensText(
                  "tok-0123456789abcdef admin a\ntok-0123456789abcdef station b\n", "t"),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("duplicate")));
  EXPECT_THAT(Authorizer::FromTokensText("# nothing\n", "t"),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("no tokens")));
  EXPECT_THAT(Authorizer::FromTokensFile("/nonexistent/tokens"),
              StatusIs(absl::StatusCode::kNotFound));
}

TEST(AuthTest, ChecksTokensAndRoles) {
  GYRO_ASSERT_OK_AND_ASSIGN(
      Authorizer auth, Authorizer::FromTokensText("nav-token-0123456789 navigation nav\n", "t"));
  EXPECT_THAT(auth.Check(std::nullopt, Permission::kCompensate),
              StatusIs(absl::StatusCode::kUnauthenticated));
  EXPECT_THAT(auth.Check(std::string("nav-token-0123456789"), Permission::kCompensate),
              StatusIs(absl::StatusCode::kUnauthenticated));  // no "Bearer "
  EXPECT_THAT(auth.Check(std::string("Bearer nav-token-012345678"), Permission::kCompensate),
              StatusIs(absl::StatusCode::kUnauthenticated));
  EXPECT_THAT(auth.Check(std::string("Bearer nav-token-0123456789"), Permission::kExport), IsOk());
  EXPECT_THAT(auth.Check(std::string("Bearer nav-token-0123456789"), Permission::kTrain),
              StatusIs(absl::StatusCode::kPermissionDenied,
                       AllOf(HasSubstr("navigation"), HasSubstr("train"))));
}

TEST(AuthTest, RoleMatrix) {
  const Permission all[] = {
      Permission::kTrain,        Permission::kCompensate, Permission::kEvaluate,
      Permission::kReadRegistry, Permission::kExport,     Permission::kSetAlias,
      Permission::kDelete,       Permission::kImport,     Permission::kSetScaleFactor};
  for (Permission p : all) EXPECT_TRUE(RoleAllows(Role::kAdmin, p));
  EXPECT_TRUE(RoleAllows(Role::kStation, Permission::kTrain));
  EXPECT_TRUE(RoleAllows(Role::kStation, Permission::kEvaluate));
  EXPECT_TRUE(RoleAllows(Role::kStation, Permission::kReadRegistry));
  EXPECT_FALSE(RoleAllows(Role::kStation, Permission::kExport));
  EXPECT_FALSE(RoleAllows(Role::kStation, Permission::kSetAlias));
  EXPECT_TRUE(RoleAllows(Role::kStation, Permission::kSetScaleFactor));
  EXPECT_FALSE(RoleAllows(Role::kNavigation, Permission::kSetScaleFactor));
  EXPECT_TRUE(RoleAllows(Role::kNavigation, Permission::kCompensate));
  EXPECT_TRUE(RoleAllows(Role::kNavigation, Permission::kExport));
  EXPECT_FALSE(RoleAllows(Role::kNavigation, Permission::kTrain));
  EXPECT_FALSE(RoleAllows(Role::kNavigation, Permission::kImport));
  EXPECT_FALSE(RoleAllows(Role::kNavigation, Permission::kDelete));
}

TEST(AuthTest, OpenAllowsEverything) {
  const Authorizer open = Authorizer::Open();
  GYRO_ASSERT_OK_AND_ASSIGN(Caller c, open.Check(std::nullopt, Permission::kDelete));
  EXPECT_EQ(c.name, "anonymous");
}

}  // namespace
}  // namespace gyrocomp
