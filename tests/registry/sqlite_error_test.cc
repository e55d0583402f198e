#include "registry/sqlite_error.h"

#include <sqlite3.h>

#include <stdexcept>
#include <string>

#include "SQLiteCpp/Exception.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::registry_internal {
namespace {

using ::gyrocomp::testing::StatusIs;
using ::testing::AllOf;
using ::testing::HasSubstr;

absl::StatusCode CodeOf(int sqlite_code) {
  return StatusFromSqliteCode(sqlite_code, "msg", "op").code();
}

TEST(SqliteErrorTest, MapsResultCodes) {
  EXPECT_EQ(CodeOf(SQLITE_BUSY), absl::StatusCode::kUnavailable);
  EXPECT_EQ(CodeOf(SQLITE_BUSY_SNAPSHOT), absl::StatusCode::kUnavailable);
  EXPECT_EQ(CodeOf(SQLITE_LOCKED), absl::StatusCode::kUnavailable);
  EXPECT_EQ(CodeOf(SQLITE_CANTOPEN), absl::StatusCode::kUnavailable);
  EXPECT_EQ(CodeOf(SQLITE_FULL), absl::StatusCode::kResourceExhausted);
  EXPECT_EQ(CodeOf(SQLITE_TOOBIG), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(CodeOf(SQLITE_CONSTRAINT_UNIQUE), absl::StatusCode::kAlreadyExists);
  EXPECT_EQ(CodeOf(SQLITE_CONSTRAINT_PRIMARYKEY), absl::StatusCode::kAlreadyExists);
  EXPECT_EQ(CodeOf(SQLITE_CONSTRAINT_CHECK), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(CodeOf(SQLITE_CONSTRAINT_NOTNULL), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(CodeOf(SQLITE_CONSTRAINT_FOREIGNKEY), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(CodeOf(SQLITE_CONSTRAINT_TRIGGER), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(CodeOf(SQLITE_NOTADB), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(CodeOf(SQLITE_READONLY), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(CodeOf(SQLITE_CORRUPT), absl::StatusCode::kDataLoss);
  EXPECT_EQ(CodeOf(SQLITE_IOERR_WRITE), absl::StatusCode::kInternal);
  EXPECT_EQ(CodeOf(SQLITE_ERROR), absl::StatusCode::kInternal);
  EXPECT_EQ(CodeOf(-1), absl::StatusCode::kInternal);
}

TEST(SqliteErrorTest, MessageNamesTheOperationAndSqliteMessage) {
  EXPECT_THAT(StatusFromSqliteCode(SQLITE_FULL, "database or disk is full", "put version"),
              StatusIs(absl::StatusCode::kResourceExhausted,
                       AllOf(HasSubstr("put version"), HasSubstr("database or disk is full"))));
}

TEST(SqliteErrorTest, GuardTurnsExceptionsIntoStatuses) {
  absl::Status busy = GuardSqlite("write", []() -> absl::Status {
    throw SQLite::Exception("database is locked", SQLITE_BUSY);
  });
  EXPECT_THAT(busy, StatusIs(absl::StatusCode::kUnavailable, HasSubstr("database is locked")));
  EXPECT_TRUE(IsRetryable(busy));

  absl::StatusOr<int> other =
      GuardSqlite("read", []() -> absl::StatusOr<int> { throw std::runtime_error("boom"); });
  EXPECT_THAT(other, StatusIs(absl::StatusCode::kInternal, HasSubstr("boom")));
  EXPECT_FALSE(IsRetryable(other.status()));

  absl::StatusOr<int> fine = GuardSqlite("read", [] { return absl::StatusOr<int>(3); });
  ASSERT_TRUE(fine.ok());
  EXPECT_EQ(*fine, 3);
}

}  // namespace
}  // namespace gyrocomp::registry_internal
