#ifndef GYROCOMP_TESTS_REGISTRY_REGISTRY_TEST_UTIL_H_
#define GYROCOMP_TESTS_REGISTRY_REGISTRY_TEST_UTIL_H_

// Shared helpers for the registry tests: a scratch directory per test, and
// the fixture that runs one suite against both backends (a real SQLite file,
// a real PostgreSQL database).

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>

#include "SQLiteCpp/Database.h"
#include "absl/status/statusor.h"
#include "gtest/gtest.h"
#include "registry/model_registry.h"
#include "registry/registry_factory.h"
#include "registry/sqlite_registry.h"
#include "tests/testutil/postgres_cluster.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::testing {

// A fresh directory under the system temp dir, removed with its contents.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "gyrocomp-registry-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      ADD_FAILURE() << "mkdtemp failed for " << pattern;
    }
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string File(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

// A minimal valid version for `serial`.
inline NewModelVersion MakeVersion(const std::string& serial,
                                   const std::string& model_bytes = "model") {
  NewModelVersion v;
  v.serial = serial;
  v.model_bytes = model_bytes;
  v.recipe = "default";
  v.report_json = "{}";
  v.data_fingerprint = std::string(64, 'a');
  v.station = "bench-1";
  v.actor = "tester";
  return v;
}

// Puts a minimal version and returns its number (0 after a test failure).
inline std::int64_t PutOrZero(ModelRegistry& registry, const std::string& serial,
                              const std::string& model_bytes) {
  auto info = registry.PutVersion(MakeVersion(serial, model_bytes));
  EXPECT_TRUE(info.ok()) << info.status();
  return info.ok() ? info->version : 0;
}

// The backends the shared registry suite runs against.
enum class Backend { kSqlite, kPostgres };

inline std::string BackendName(const ::testing::TestParamInfo<Backend>& info) {
  return info.param == Backend::kSqlite ? "Sqlite" : "Postgres";
}

// One empty store per test: an SQLite file in a scratch dir, or a fresh
// database in the binary's shared PostgreSQL cluster.
class TestStore {
 public:
  explicit TestStore(Backend backend) : backend_(backend) {
    if (backend_ == Backend::kSqlite) {
      location_ = scratch_.File("registry.db");
      return;
    }
    absl::StatusOr<std::string> db = PostgresCluster::Shared().NewDatabase();
    if (!db.ok()) ADD_FAILURE() << db.status();
    location_ = db.ok() ? *db : "";
  }

  Backend backend() const { return backend_; }
  // The file path or the postgresql:// URI.
  const std::string& location() const { return location_; }
  // Another registry instance on the same store (as a second replica or
  // process would open it).
  absl::StatusOr<std::unique_ptr<ModelRegistry>> Open() const { return OpenRegistry(location_); }
  // Runs raw SQL on the store, bypassing the registry.
  void Exec(const std::string& sql) const {
    if (backend_ == Backend::kSqlite) {
      SQLite::Database raw(location_, SQLite::OPEN_READWRITE);
      raw.exec(sql);
      return;
    }
    ASSERT_THAT(PostgresCluster::Exec(location_, sql), IsOk());
  }
  std::int64_t CountRows(const std::string& table) const {
    const std::string sql = "SELECT count(*) FROM " + table;
    if (backend_ == Backend::kSqlite) {
      SQLite::Database raw(location_, SQLite::OPEN_READONLY);
      return raw.execAndGet(sql).getInt64();
    }
    absl::StatusOr<std::string> text = PostgresCluster::QueryText(location_, sql);
    EXPECT_THAT(text, IsOk());
    return text.ok() ? std::stoll(*text) : -1;
  }
  // Makes every insert into alias_history fail with "history refused" (a
  // failure deep inside a write transaction), or undoes that.
  void RefuseHistoryInserts(bool refuse) const {
    if (backend_ == Backend::kSqlite) {
      Exec(refuse ? "CREATE TRIGGER refuse_history BEFORE INSERT ON "
                    "alias_history BEGIN SELECT RAISE(ABORT, 'history "
                    "refused'); END"
                  : "DROP TRIGGER refuse_history");
      return;
    }
    Exec(refuse ? "CREATE FUNCTION refuse_history() RETURNS trigger "
                  "LANGUAGE plpgsql AS $$ BEGIN RAISE EXCEPTION 'history "
                  "refused'; END $$; CREATE TRIGGER refuse_history BEFORE "
                  "INSERT ON alias_history FOR EACH ROW EXECUTE FUNCTION "
                  "refuse_history()"
                : "DROP TRIGGER refuse_history ON alias_history; "
                  "DROP FUNCTION refuse_history()");
  }

 private:
  Backend backend_;
  ScratchDir scratch_;
  std::string location_;
};

// Fixture of the shared suite: `registry_` open on a fresh store of the
// backend under test.
class RegistryTest : public ::testing::TestWithParam<Backend> {
 protected:
  RegistryTest() : store_(GetParam()) {}

  void SetUp() override {
    auto opened = store_.Open();
    ASSERT_TRUE(opened.ok()) << opened.status();
    registry_ = *std::move(opened);
  }

  // Puts a version and returns its number (0 after a test failure).
  std::int64_t Put(const std::string& serial, const std::string& model_bytes = "model") {
    return PutOrZero(*registry_, serial, model_bytes);
  }

  TestStore store_;
  std::unique_ptr<ModelRegistry> registry_;
};

// Instantiates a suite whose fixture derives from RegistryTest for both
// backends; test names end in /Sqlite or /Postgres.
#define GYRO_REGISTRY_SUITE(fixture)                                                   \
  INSTANTIATE_TEST_SUITE_P(Backends, fixture,                                          \
                           ::testing::Values(::gyrocomp::testing::Backend::kSqlite,    \
                                             ::gyrocomp::testing::Backend::kPostgres), \
                           ::gyrocomp::testing::BackendName)

// Fixture of the SQLite-only tests (file modes, pragmas, SQLite locks):
// `registry_` open on scratch_.File("registry.db").
class SqliteRegistryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    db_path_ = scratch_.File("registry.db");
    auto opened = OpenSqliteRegistry(db_path_);
    ASSERT_TRUE(opened.ok()) << opened.status();
    registry_ = *std::move(opened);
  }

  std::int64_t Put(const std::string& serial, const std::string& model_bytes = "model") {
    return PutOrZero(*registry_, serial, model_bytes);
  }

  ScratchDir scratch_;
  std::string db_path_;
  std::unique_ptr<ModelRegistry> registry_;
};

}  // namespace gyrocomp::testing

#endif  // GYROCOMP_TESTS_REGISTRY_REGISTRY_TEST_UTIL_H_
