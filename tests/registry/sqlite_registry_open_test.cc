// OpenSqliteRegistry: file creation, identity checks, migrations, pragmas and
// the integrity check.

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "SQLiteCpp/Database.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "registry/model_registry.h"
#include "registry/sqlite_registry.h"
#include "registry/sqlite_schema.h"
#include "tests/registry/registry_test_util.h"
#include "tests/testutil/file_mode.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::testing {
namespace {

using registry_internal::kApplicationId;
using registry_internal::kSchemaVersion;
using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr auto kPrecondition = absl::StatusCode::kFailedPrecondition;

TEST(SqliteRegistryOpenTest, CreatesParentDirsAndFileWithMode0600) {
  ScratchDir dir;
  const std::string path = dir.File("a/b/registry.db");
  // A permissive umask must not widen the file's mode.
  const mode_t old_umask = ::umask(0);
  auto registry = OpenSqliteRegistry(path);
  ::umask(old_umask);
  ASSERT_THAT(registry, IsOk());
  EXPECT_EQ(FileMode(path), 0600u);
  ASSERT_THAT((*registry)->PutVersion(MakeVersion("G1")), IsOk());
  // SQLite gives the WAL the database file's mode.
  ASSERT_TRUE(std::filesystem::exists(path + "-wal"));
  EXPECT_EQ(FileMode(path + "-wal"), 0600u);
  ASSERT_TRUE(std::filesystem::exists(path + "-shm"));
  EXPECT_EQ(FileMode(path + "-shm"), 0600u);
  // The directory made for it is the owner's alone.
  EXPECT_EQ(FileMode(dir.File("a/b")), 0700u);
}

TEST(SqliteRegistryOpenTest, SetsIdentityWalAndForeignKeys) {
  ScratchDir dir;
  const std::string path = dir.File("registry.db");
  ASSERT_THAT(OpenSqliteRegistry(path), IsOk());
  SQLite::Database raw(path, SQLite::OPEN_READONLY);
  EXPECT_EQ(raw.execAndGet("PRAGMA application_id").getInt(), kApplicationId);
  EXPECT_EQ(raw.execAndGet("PRAGMA application_id").getInt(), 0x4759524F);
  EXPECT_EQ(raw.execAndGet("PRAGMA user_version").getInt(), kSchemaVersion);
  EXPECT_EQ(raw.execAndGet("PRAGMA journal_mode").getString(), "wal");
  for (const char* table : {"gyros", "model_versions", "aliases", "alias_history"}) {
    EXPECT_TRUE(raw.tableExists(table)) << table;
  }
}

TEST(SqliteRegistryOpenTest, MissingFileWithoutCreateIsNotFound) {
  ScratchDir dir;
  RegistryOptions options;
  options.create_if_missing = false;
  EXPECT_THAT(OpenSqliteRegistry(dir.File("none.db"), options),
              StatusIs(absl::StatusCode::kNotFound, HasSubstr("none.db")));
  EXPECT_FALSE(std::filesystem::exists(dir.File("none.db")));
}

TEST(SqliteRegistryOpenTest, RejectsBadOptionsAndPath) {
  ScratchDir dir;
  RegistryOptions options;
  options.busy_timeout_ms = -1;
  EXPECT_THAT(OpenSqliteRegistry(dir.File("r.db"), options),
              StatusIs(absl::StatusCode::kInvalidArgument));
  options = RegistryOptions{};
  options.max_idle_connections = 0;
  EXPECT_THAT(OpenSqliteRegistry(dir.File("r.db"), options),
              StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(OpenSqliteRegistry(""), StatusIs(absl::StatusCode::kInvalidArgument));
}

TEST(SqliteRegistryOpenTest, ForeignApplicationIdIsRefusedAndUntouched) {
  ScratchDir dir;
  const std::string path = dir.File("other.db");
  {
    SQLite::Database other(path, SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
    other.exec("PRAGMA application_id = 1234; CREATE TABLE t (x INTEGER);");
  }
  EXPECT_THAT(OpenSqliteRegistry(path),
              StatusIs(kPrecondition, AllOf(HasSubstr("not a gyrocomp"), HasSubstr("0x000004D2"))));
  SQLite::Database raw(path, SQLite::OPEN_READONLY);
  EXPECT_EQ(raw.execAndGet("PRAGMA journal_mode").getString(), "delete");
  EXPECT_FALSE(raw.tableExists("gyros"));
}

TEST(SqliteRegistryOpenTest, DatabaseWithTablesButNoApplicationIdIsRefused) {
  ScratchDir dir;
  const std::string path = dir.File("plain.db");
  {
    SQLite::Database other(path, SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
    other.exec("CREATE TABLE gyros (serial TEXT)");
  }
  EXPECT_THAT(OpenSqliteRegistry(path), StatusIs(kPrecondition));
}

TEST(SqliteRegistryOpenTest, NonSqliteFileIsRefused) {
  ScratchDir dir;
  const std::string path = dir.File("notes.txt");
  {
    std::ofstream out(path);
    out << "this is not a database, just some text that is long enough to "
           "look like a file header and then some more text to be sure.\n";
  }
  EXPECT_THAT(OpenSqliteRegistry(path), StatusIs(kPrecondition));
}

TEST(SqliteRegistryOpenTest, NewerSchemaVersionIsRefused) {
  ScratchDir dir;
  const std::string path = dir.File("registry.db");
  {
    GYRO_ASSERT_OK_AND_ASSIGN(auto registry, OpenSqliteRegistry(path));
    ASSERT_THAT(registry->PutVersion(MakeVersion("G1")), IsOk());
  }
  {
    SQLite::Database raw(path, SQLite::OPEN_READWRITE);
    raw.exec("PRAGMA user_version = " + std::to_string(kSchemaVersion + 1));
  }
  EXPECT_THAT(
      OpenSqliteRegistry(path),
      StatusIs(kPrecondition, HasSubstr("schema version " + std::to_string(kSchemaVersion + 1))));
}

TEST(SqliteRegistryOpenTest, TwoOpenersOfOneFileMigrateOnce) {
  ScratchDir dir;
  const std::string path = dir.File("registry.db");
  GYRO_ASSERT_OK_AND_ASSIGN(auto first, OpenSqliteRegistry(path));
  GYRO_ASSERT_OK_AND_ASSIGN(auto second, OpenSqliteRegistry(path));
  GYRO_ASSERT_OK_AND_ASSIGN(ModelVersionInfo a, first->PutVersion(MakeVersion("G1")));
  GYRO_ASSERT_OK_AND_ASSIGN(ModelVersionInfo b, second->PutVersion(MakeVersion("G1")));
  EXPECT_EQ(a.version, 1);
  EXPECT_EQ(b.version, 2);
  GYRO_ASSERT_OK_AND_ASSIGN(StoredModel seen, first->GetVersion("G1", 2, false));
  EXPECT_EQ(seen.info.version, 2);
}

TEST_F(SqliteRegistryTest, IntegrityCheckReportsForeignKeyViolations) {
  ASSERT_EQ(Put("G1"), 1);
  {
    // Bypasses the registry (and foreign keys) to plant a dangling alias.
    SQLite::Database raw(db_path_, SQLite::OPEN_READWRITE);
    raw.exec("PRAGMA foreign_keys = OFF");
    raw.exec(
        "INSERT INTO aliases (serial, alias, version, updated_at) "
        "VALUES ('G1', 'ghost', 42, 0)");
  }
  EXPECT_THAT(registry_->CheckIntegrity(),
              StatusIs(absl::StatusCode::kDataLoss, HasSubstr("foreign key violation in aliases")));
}

TEST_F(SqliteRegistryTest, SchemaRefusesDeletingAnAliasedVersion) {
  ASSERT_EQ(Put("G1"), 1);
  ASSERT_THAT(registry_->SetAlias("G1", "prod", 1, 0, "me"), IsOk());
  // The foreign key backs up DeleteVersion's own alias check.
  SQLite::Database raw(db_path_, SQLite::OPEN_READWRITE);
  raw.exec("PRAGMA foreign_keys = ON");
  EXPECT_THROW(raw.exec("DELETE FROM model_versions WHERE serial = 'G1' AND version = 1"),
               SQLite::Exception);
}

}  // namespace
}  // namespace gyrocomp::testing
