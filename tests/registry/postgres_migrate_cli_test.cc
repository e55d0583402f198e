// gyrocomp-registry-migrate as a command: SQLite -> PostgreSQL -> SQLite
// with the same checksums at every step, and each documented exit status:
// 0 copied, 2 usage error, 1 for a source that cannot be read (missing
// file, unreachable server, not a registry), a target that is not empty or
// cannot be reached, and a checksum that differs; nothing written then.

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "SQLiteCpp/Database.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "registry/postgres_registry.h"
#include "registry/sqlite_registry.h"
#include "tests/registry/registry_test_util.h"
#include "tests/testutil/postgres_cluster.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::testing {
namespace {

using ::testing::HasSubstr;

struct MigrateRun {
  int exit_code = -1;
  std::string out;
  std::string err;
  // table -> sha256 from the lines "TABLE ROWS SHA256 match".
  std::map<std::string, std::string> checksums;
};

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class PostgresMigrateCliTest : public ::testing::Test {
 protected:
  void SetUp() override { GYRO_ASSERT_OK_AND_ASSIGN(pg_, PostgresCluster::Shared().NewDatabase()); }

  MigrateRun Migrate(const std::vector<std::string>& args) {
    std::string command = GYROCOMP_MIGRATE_PATH;
    for (const std::string& a : args) absl::StrAppend(&command, " '", a, "'");
    const std::string out = scratch_.File("out"), err = scratch_.File("err");
    absl::StrAppend(&command, " >", out, " 2>", err);
    const int status = std::system(command.c_str());
    MigrateRun run;
    run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    run.out = Slurp(out);
    run.err = Slurp(err);
    for (absl::string_view line : absl::StrSplit(run.out, '\n')) {
      std::vector<std::string> f = absl::StrSplit(line, ' ', absl::SkipEmpty());
      if (f.size() == 4 && f[3] == "match") run.checksums[f[0]] = f[2];
    }
    return run;
  }

  // Two gyros, a deleted version, aliases moved, text with NUL bytes, a
  // shadow comparison of doubles that need every bit.
  void FillSqlite(const std::string& path) {
    GYRO_ASSERT_OK_AND_ASSIGN(auto r, OpenSqliteRegistry(path));
    for (int i = 0; i < 3; ++i) {
      NewModelVersion v = MakeVersion("MIG-1", std::string("model\0", 6) + std::to_string(i));
      v.notes = std::string("nul \0 and \xff", 11);
      ASSERT_THAT(r->PutVersion(v), IsOk());
    }
    ASSERT_THAT(r->PutVersion(MakeVersion("MIG-2")), IsOk());
    ASSERT_THAT(r->SetAlias("MIG-1", "production", 1, 0, "alice"), IsOk());
    ASSERT_THAT(r->SetAlias("MIG-1", "production", 2, 1, "bob"), IsOk());
    ASSERT_THAT(r->DeleteVersion("MIG-1", 3), IsOk());
    ASSERT_THAT(r->SetScaleFactor("MIG-1", 1.0 / 1.6, "carol"), IsOk());
    ShadowComparison c;
    c.serial = "MIG-1";
    c.primary_version = 2;
    c.shadow_version = 1;
    c.sample_period_s = 1.0;
    c.sums.samples = 64;
    c.sums.primary = {.sum = 0.1 + 0.2, .sum_sq = 1.0 / 3.0, .flagged = 1, .allan = {}};
    c.sums.shadow = {.sum = -2.0 / 3.0, .sum_sq = 1e-310, .flagged = 0, .allan = {}};
    c.sums.primary.allan.num_diffs[0] = c.sums.shadow.allan.num_diffs[0] = 31;
    c.sums.primary.allan.sum_sq_diff[0] = 1.0 / 7.0;
    c.sums.shadow.allan.sum_sq_diff[0] = 1.0 / 9.0;
    ASSERT_THAT(r->AddShadowComparison(c), IsOk());
  }

  std::string PgCount(const std::string& uri, const std::string& table) {
    absl::StatusOr<std::string> n =
        PostgresCluster::QueryText(uri, absl::StrCat("SELECT count(*) FROM ", table));
    EXPECT_THAT(n, IsOk());
    return n.ok() ? *n : "?";
  }

  ScratchDir scratch_;
  std::string pg_;
};

TEST_F(PostgresMigrateCliTest, SqliteToPostgresAndBackKeepsTheChecksums) {
  const std::string source = scratch_.File("source.db");
  FillSqlite(source);
  const MigrateRun there = Migrate({"--from", source, "--to", pg_});
  ASSERT_EQ(there.exit_code, 0) << there.err;
  EXPECT_EQ(there.checksums.size(), 8u) << there.out;
  EXPECT_THAT(there.out, HasSubstr("migrated "));

  const std::string back = scratch_.File("back.db");
  const MigrateRun home = Migrate({"--from", pg_, "--to", back});
  ASSERT_EQ(home.exit_code, 0) << home.err;
  // The rows read from PostgreSQL hash as the SQLite source's did, and so
  // do the rows read back from the new file.
  EXPECT_EQ(home.checksums, there.checksums) << there.out << home.out;

  GYRO_ASSERT_OK_AND_ASSIGN(auto r, OpenSqliteRegistry(back));
  EXPECT_THAT(r->CheckIntegrity(), IsOk());
  GYRO_ASSERT_OK_AND_ASSIGN(std::vector<ShadowComparison> compared,
                            r->ListShadowComparisons("MIG-1"));
  ASSERT_EQ(compared.size(), 1u);
  EXPECT_EQ(compared[0].sums.primary.sum, 0.1 + 0.2);
  EXPECT_EQ(compared[0].sums.shadow.sum_sq, 1e-310);
  EXPECT_EQ(compared[0].sums.shadow.allan.sum_sq_diff[0], 1.0 / 9.0);
  GYRO_ASSERT_OK_AND_ASSIGN(StoredModel v2, r->GetVersion("MIG-1", 2, true));
  EXPECT_EQ(v2.model_bytes, std::string("model\0", 6) + "1");
  EXPECT_EQ(v2.info.notes, std::string("nul \0 and \xff", 11));
  EXPECT_THAT(r->Resolve("MIG-1", "production"), IsOkAndHolds(2));
  GYRO_ASSERT_OK_AND_ASSIGN(auto history, r->AliasHistory("MIG-1", "production"));
  ASSERT_EQ(history.size(), 2u);
  EXPECT_EQ(history[1].actor, "bob");
  // The counters came along: the deleted 3 stays retired, ids go on.
  GYRO_ASSERT_OK_AND_ASSIGN(ModelVersionInfo next, r->PutVersion(MakeVersion("MIG-1")));
  EXPECT_EQ(next.version, 4);
  GYRO_ASSERT_OK_AND_ASSIGN(AliasEvent moved, r->SetAlias("MIG-1", "production", 4, 2, "carol"));
  EXPECT_EQ(moved.id, 3);
}

TEST_F(PostgresMigrateCliTest, UsageErrorsExitTwo) {
  const std::string file = scratch_.File("a.db");
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{},
                                             {"--from", file},
                                             {"--to", pg_},
                                             {"--from", file, "--to", scratch_.File("b.db")},
                                             {"--from", pg_, "--to", pg_},
                                             {"--from", file, "--to", pg_, "--bogus"}}) {
    const MigrateRun run = Migrate(args);
    EXPECT_EQ(run.exit_code, 2) << absl::StrJoin(args, " ") << ": " << run.err;
    EXPECT_FALSE(run.err.empty());
  }
  EXPECT_FALSE(std::filesystem::exists(file));
  EXPECT_THAT(PostgresCluster::QueryText(pg_,
                                         "SELECT count(*) FROM pg_tables WHERE "
                                         "schemaname = 'public'"),
              IsOkAndHolds(std::string("0")));
}

TEST_F(PostgresMigrateCliTest, UnreadableSourceExitsOneAndWritesNothing) {
  const std::string target = scratch_.File("target.db");
  // No such SQLite file.
  MigrateRun run = Migrate({"--from", scratch_.File("none.db"), "--to", pg_});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err, HasSubstr("NOT_FOUND"));
  // No server at the source's address.
  const std::string nowhere =
      absl::StrCat("postgresql://postgres@127.0.0.1:", PostgresCluster::FreePort(), "/x");
  run = Migrate({"--from", nowhere, "--to", target});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err, HasSubstr("UNAVAILABLE"));
  EXPECT_FALSE(std::filesystem::exists(target));
  // A database that is not a registry: refused, and left without tables.
  run = Migrate({"--from", pg_, "--to", target});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err, HasSubstr("no gyrocomp registry"));
  EXPECT_FALSE(std::filesystem::exists(target));
  EXPECT_THAT(PostgresCluster::QueryText(pg_,
                                         "SELECT count(*) FROM pg_tables WHERE "
                                         "schemaname = 'public'"),
              IsOkAndHolds(std::string("0")));
}

TEST_F(PostgresMigrateCliTest, UnreachableOrNonEmptyTargetExitsOneAndIsLeftAlone) {
  const std::string source = scratch_.File("source.db");
  FillSqlite(source);
  const std::string nowhere =
      absl::StrCat("postgresql://postgres@127.0.0.1:", PostgresCluster::FreePort(), "/x");
  MigrateRun run = Migrate({"--from", source, "--to", nowhere});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err, HasSubstr("UNAVAILABLE"));

  // PostgreSQL target holding a gyro.
  {
    GYRO_ASSERT_OK_AND_ASSIGN(auto target, OpenPostgresRegistry(pg_));
    ASSERT_THAT(target->PutVersion(MakeVersion("OTHER")), IsOk());
  }
  run = Migrate({"--from", source, "--to", pg_});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err, HasSubstr("already holds 1 gyros"));
  EXPECT_EQ(PgCount(pg_, "model_versions"), "1");

  // SQLite target holding a gyro (the way back).
  run = Migrate({"--from", pg_, "--to", source});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err, HasSubstr("already holds 2 gyros"));
  SQLite::Database raw(source, SQLite::OPEN_READONLY);
  EXPECT_EQ(raw.execAndGet("SELECT count(*) FROM model_versions").getInt64(), 3);
}

TEST_F(PostgresMigrateCliTest, ChecksumMismatchExitsOneAndRollsBack) {
  const std::string source = scratch_.File("source.db");
  FillSqlite(source);
  // A target that changes what it is given: the read-back differs.
  { GYRO_ASSERT_OK_AND_ASSIGN(auto target, OpenPostgresRegistry(pg_)); }
  ASSERT_THAT(
      PostgresCluster::Exec(pg_,
                            "CREATE FUNCTION tamper() RETURNS trigger LANGUAGE plpgsql AS $$ BEGIN "
                            "NEW.notes := 'tampered'::bytea; RETURN NEW; END $$; "
                            "CREATE TRIGGER tamper BEFORE INSERT ON model_versions FOR EACH ROW "
                            "EXECUTE FUNCTION tamper()"),
      IsOk());
  MigrateRun run = Migrate({"--from", source, "--to", pg_});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err, HasSubstr("DATA_LOSS"));
  EXPECT_THAT(run.err, HasSubstr("model_versions differs after the copy"));
  EXPECT_EQ(PgCount(pg_, "gyros"), "0");
  EXPECT_EQ(PgCount(pg_, "model_versions"), "0");
  ASSERT_THAT(PostgresCluster::Exec(pg_, "DROP TRIGGER tamper ON model_versions"), IsOk());

  // The way back, into an SQLite file that does the same.
  run = Migrate({"--from", source, "--to", pg_});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string back = scratch_.File("back.db");
  { GYRO_ASSERT_OK_AND_ASSIGN(auto r, OpenSqliteRegistry(back)); }
  {
    SQLite::Database raw(back, SQLite::OPEN_READWRITE);
    raw.exec(
        "CREATE TRIGGER tamper AFTER INSERT ON aliases BEGIN UPDATE aliases SET updated_at = 0 "
        "WHERE serial = NEW.serial AND alias = NEW.alias; END");
  }
  run = Migrate({"--from", pg_, "--to", back});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err, HasSubstr("aliases differs after the copy"));
  SQLite::Database raw(back, SQLite::OPEN_READONLY);
  EXPECT_EQ(raw.execAndGet("SELECT count(*) FROM gyros").getInt64(), 0);
}

}  // namespace
}  // namespace gyrocomp::testing
