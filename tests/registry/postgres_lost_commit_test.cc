// The PostgreSQL backend when the connection breaks mid-write, through a
// proxy that breaks it at an exact protocol point (tests/testutil/
// pg_fault_proxy.h): a COMMIT whose reply is lost returns UNKNOWN and is
// never retried (the write happened once, no duplicate version); a
// connection lost inside the transaction, before COMMIT, is retried on a
// fresh connection and the write lands exactly once.

#include <cstdint>
#include <memory>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "registry/postgres_registry.h"
#include "tests/registry/registry_test_util.h"
#include "tests/testutil/pg_fault_proxy.h"
#include "tests/testutil/postgres_cluster.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::testing {
namespace {

using ::testing::HasSubstr;
using Fault = PgFaultProxy::Fault;

class PostgresLostCommitTest : public ::testing::Test {
 protected:
  void SetUp() override {
    GYRO_ASSERT_OK_AND_ASSIGN(direct_uri_, PostgresCluster::Shared().NewDatabase());
    proxy_ = std::make_unique<PgFaultProxy>(PostgresCluster::Shared().port());
    ASSERT_NE(proxy_->port(), 0);
    // The same database through the proxy.
    const std::string dbname = direct_uri_.substr(direct_uri_.rfind('/') + 1);
    const std::string proxied =
        absl::StrCat("postgresql://postgres@127.0.0.1:", proxy_->port(), "/", dbname);
    GYRO_ASSERT_OK_AND_ASSIGN(registry_, OpenPostgresRegistry(proxied));
  }

  std::string Count(const std::string& sql) {
    absl::StatusOr<std::string> n = PostgresCluster::QueryText(direct_uri_, sql);
    EXPECT_THAT(n, IsOk());
    return n.ok() ? *n : "?";
  }

  std::string direct_uri_;  // bypasses the proxy
  std::unique_ptr<PgFaultProxy> proxy_;
  std::unique_ptr<ModelRegistry> registry_;
};

TEST_F(PostgresLostCommitTest, LostCommitReplyOnPutIsUnknownAndNotRetried) {
  ASSERT_EQ(PutOrZero(*registry_, "LOST-1", "first"), 1);
  proxy_->Arm(Fault::kDropCommitReply);
  absl::StatusOr<ModelVersionInfo> put = registry_->PutVersion(MakeVersion("LOST-1", "second"));
  EXPECT_EQ(proxy_->faults_done(), 1);
  EXPECT_THAT(put, StatusIs(absl::StatusCode::kUnknown, HasSubstr("may or may not")));
  // The COMMIT reached the server: version 2 is there, once; no retry
  // wrote a version 3.
  EXPECT_EQ(Count("SELECT count(*) FROM model_versions WHERE serial = 'LOST-1'"), "2");
  EXPECT_EQ(Count("SELECT max(version) FROM model_versions WHERE serial = 'LOST-1'"), "2");
  EXPECT_EQ(Count("SELECT next_version FROM gyros WHERE serial = 'LOST-1'"), "3");
  // Re-reading, as the message says, shows it; the registry carries on.
  GYRO_ASSERT_OK_AND_ASSIGN(StoredModel second, registry_->GetVersion("LOST-1", 2, true));
  EXPECT_EQ(second.model_bytes, "second");
  EXPECT_EQ(PutOrZero(*registry_, "LOST-1", "third"), 3);
  EXPECT_THAT(registry_->CheckIntegrity(), IsOk());
}

TEST_F(PostgresLostCommitTest, LostCommitReplyOnAliasMoveIsUnknownWithOneHistoryRow) {
  ASSERT_EQ(PutOrZero(*registry_, "LOST-2", "a"), 1);
  ASSERT_EQ(PutOrZero(*registry_, "LOST-2", "b"), 2);
  ASSERT_THAT(registry_->SetAlias("LOST-2", "production", 1, 0, "me"), IsOk());
  proxy_->Arm(Fault::kDropCommitReply);
  EXPECT_THAT(registry_->SetAlias("LOST-2", "production", 2, 1, "me"),
              StatusIs(absl::StatusCode::kUnknown, HasSubstr("may or may not")));
  EXPECT_EQ(proxy_->faults_done(), 1);
  EXPECT_EQ(Count("SELECT count(*) FROM alias_history WHERE serial = 'LOST-2'"), "2");
  GYRO_ASSERT_OK_AND_ASSIGN(std::int64_t production, registry_->Resolve("LOST-2", "production"));
  EXPECT_EQ(production, 2);
  // A blind retry of the compare-and-set would now fail; the caller
  // re-reads instead.
  EXPECT_THAT(registry_->SetAlias("LOST-2", "production", 2, 1, "me"),
              StatusIs(absl::StatusCode::kFailedPrecondition));
  EXPECT_THAT(registry_->CheckIntegrity(), IsOk());
}

TEST_F(PostgresLostCommitTest, ConnectionLostBeforeCommitIsRetriedOnce) {
  ASSERT_EQ(PutOrZero(*registry_, "LOST-3", "first"), 1);
  proxy_->Arm(Fault::kDropInTransaction);
  GYRO_ASSERT_OK_AND_ASSIGN(ModelVersionInfo put,
                            registry_->PutVersion(MakeVersion("LOST-3", "second")));
  EXPECT_EQ(proxy_->faults_done(), 1);
  EXPECT_EQ(put.version, 2);
  EXPECT_EQ(Count("SELECT count(*) FROM model_versions WHERE serial = 'LOST-3'"), "2");
  EXPECT_EQ(Count("SELECT next_version FROM gyros WHERE serial = 'LOST-3'"), "3");
  EXPECT_THAT(registry_->CheckIntegrity(), IsOk());
}

}  // namespace
}  // namespace gyrocomp::testing
