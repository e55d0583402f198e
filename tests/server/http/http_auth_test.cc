// The console's authorisation: tokens and roles as gRPC, plus the
// cross-site rules for writes.

#include "server/http/http_auth.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::IsOk;
using ::gyrocomp::testing::StatusIs;
using ::testing::HasSubstr;

constexpr const char* kTokens =
    "admin-token-0123456789 admin alice\n"
    "nav-token-0123456789ab navigation bob\n";

class HttpAuthTest : public ::testing::Test {
 protected:
  void SetUp() override {
    absl::StatusOr<Authorizer> a = Authorizer::FromTokensText(kTokens, "tokens");
    ASSERT_TRUE(a.ok()) << a.status();
    auth_ = std::make_unique<Authorizer>(*std::move(a));
  }
  static HttpCallInfo Write(const char* token) {
    return {.authorization = std::string("Bearer ") + token,
            .csrf = "1",
            .origin = "http://127.0.0.1:8080",
            .fetch_site = "same-origin",
            .host = "127.0.0.1:8080"};
  }
  std::unique_ptr<Authorizer> auth_;
};

TEST_F(HttpAuthTest, AdminMayWriteFromItsOwnOrigin) {
  absl::StatusOr<Caller> c =
      AuthorizeHttp(*auth_, Write("admin-token-0123456789"), Permission::kSetAlias, true);
  ASSERT_THAT(c.status(), IsOk());
  EXPECT_EQ(c->name, "alice");
}

TEST_F(HttpAuthTest, NavigationRoleMayReadButNotMoveAliases) {
  HttpCallInfo call = Write("nav-token-0123456789ab");
  EXPECT_THAT(AuthorizeHttp(*auth_, call, Permission::kReadRegistry, false).status(), IsOk());
  EXPECT_THAT(AuthorizeHttp(*auth_, call, Permission::kSetAlias, true).status(),
              StatusIs(absl::StatusCode::kPermissionDenied));
  EXPECT_THAT(AuthorizeHttp(*auth_, call, Permission::kDelete, true).status(),
              StatusIs(absl::StatusCode::kPermissionDenied));
}

TEST_F(HttpAuthTest, MissingOrUnknownTokenIsUnauthenticated) {
  HttpCallInfo call = Write("nope-nope-nope-nope-nope");
  EXPECT_THAT(AuthorizeHttp(*auth_, call, Permission::kReadRegistry, false).status(),
              StatusIs(absl::StatusCode::kUnauthenticated));
  call.authorization.reset();
  EXPECT_THAT(AuthorizeHttp(*auth_, call, Permission::kReadRegistry, false).status(),
              StatusIs(absl::StatusCode::kUnauthenticated));
}

TEST_F(HttpAuthTest, WritesNeedTheCsrfHeader) {
  HttpCallInfo call = Write("admin-token-0123456789");
  call.csrf.reset();
  EXPECT_THAT(AuthorizeHttp(*auth_, call, Permission::kSetAlias, true).status(),
              StatusIs(absl::StatusCode::kPermissionDenied, HasSubstr("X-Gyrocomp-CSRF")));
  // Reads do not.
  EXPECT_THAT(AuthorizeHttp(*auth_, call, Permission::kReadRegistry, false).status(), IsOk());
}

TEST_F(HttpAuthTest, WritesFromAnotherOriginAreRefused) {
  HttpCallInfo call = Write("admin-token-0123456789");
  call.origin = "http://evil.example";
  EXPECT_THAT(AuthorizeHttp(*auth_, call, Permission::kSetAlias, true).status(),
              StatusIs(absl::StatusCode::kPermissionDenied, HasSubstr("evil.example")));
  call.origin = "https://127.0.0.1:8080";  // the scheme is part of the origin
  EXPECT_THAT(AuthorizeHttp(*auth_, call, Permission::kSetAlias, true).status(),
              StatusIs(absl::StatusCode::kPermissionDenied));
  call.origin.reset();
  call.fetch_site = "cross-site";
  EXPECT_THAT(AuthorizeHttp(*auth_, call, Permission::kSetAlias, true).status(),
              StatusIs(absl::StatusCode::kPermissionDenied));
  call.fetch_site.reset();  // a non-browser client: token and CSRF header suffice
  EXPECT_THAT(AuthorizeHttp(*auth_, call, Permission::kSetAlias, true).status(), IsOk());
}

}  // namespace
}  // namespace gyrocomp
