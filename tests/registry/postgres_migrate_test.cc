// MigrateSqliteToPostgres: every row arrives, checksums agree, the target
// continues where the source left off, and a non-empty target is refused.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "registry/migrate/sqlite_to_postgres.h"
#include "registry/model_registry.h"
#include "registry/postgres_registry.h"
#include "registry/sqlite_registry.h"
#include "tests/registry/registry_test_util.h"
#include "tests/testutil/postgres_cluster.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::testing {
namespace {

using registry_migrate::MigrateSqliteToPostgres;
using registry_migrate::MigrationReport;

// Everything a registry says about itself, for comparing two of them.
std::string Dump(ModelRegistry& r) {
  std::string out;
  auto gyros = r.ListGyros({1000, ""});
  EXPECT_THAT(gyros, IsOk());
  for (const GyroInfo& g : gyros->items) {
    absl::StrAppend(&out, "gyro ", g.serial, " ", g.num_versions, " ", g.latest_version, " ",
                    absl::ToUnixMicros(g.created_at), "\n");
    auto models = r.ListModels(g.serial, {1000, ""});
    EXPECT_THAT(models, IsOk());
    for (const ModelVersionInfo& m : models->items) {
      auto stored = r.GetVersion(g.serial, m.version, true);
      EXPECT_THAT(stored, IsOk());
      absl::StrAppend(&out, " v", m.version, " ", m.recipe, "|", m.notes, "|", m.station, "|",
                      m.parent_version.value_or(-1), "|", absl::ToUnixMicros(m.created_at), "|",
                      stored->model_bytes, "\n");
    }
    auto aliases = r.ListAliases(g.serial);
    for (const AliasInfo& a : *aliases) {
      absl::StrAppend(&out, " alias ", a.alias, "=", a.version, "@",
                      absl::ToUnixMicros(a.updated_at), "\n");
    }
    auto history = r.AliasHistory(g.serial, "");
    for (const AliasEvent& e : *history) {
      absl::StrAppend(&out, " event ", e.id, " ", e.alias, " ", e.from_version.value_or(0), "->",
                      e.to_version.value_or(0), " ", e.actor, " ", absl::ToUnixMicros(e.at), "\n");
    }
    auto scale = r.GetScaleFactor(g.serial);
    EXPECT_THAT(scale, IsOk());
    absl::StrAppend(&out, " scale factor ", absl::StrFormat("%.17g", scale->value_or(0.0)), "\n");
    auto changes = r.ScaleFactorHistory(g.serial);
    EXPECT_THAT(changes, IsOk());
    for (const ScaleFactorEvent& e : *changes) {
      absl::StrAppend(&out, " scale change ", e.id, " ",
                      absl::StrFormat("%.17g", e.from_hz_per_deg_per_h.value_or(0.0)), "->",
                      absl::StrFormat("%.17g", e.to_hz_per_deg_per_h.value_or(0.0)), " ", e.actor,
                      " ", absl::ToUnixMicros(e.at), "\n");
    }
    auto comparisons = r.ListShadowComparisons(g.serial);
    EXPECT_THAT(comparisons, IsOk());
    for (const ShadowComparison& c : *comparisons) {
      const ComparisonSums& s = c.sums;
      absl::StrAppend(&out, " shadow ", c.primary_version, " vs ", c.shadow_version, " ",
                      absl::StrFormat("%a %d %a %a %d %a %a %d", c.sample_period_s, s.samples,
                                      s.primary.sum, s.primary.sum_sq, s.primary.flagged,
                                      s.shadow.sum, s.shadow.sum_sq, s.shadow.flagged),
                      " ", absl::ToUnixMicros(c.updated_at), "\n");
      for (std::size_t k = 0; k < s.primary.allan.num_diffs.size(); ++k) {
        absl::StrAppend(
            &out, "  octave ", k, " ",
            absl::StrFormat("%d %a %a", s.primary.allan.num_diffs[k],
                            s.primary.allan.sum_sq_diff[k], s.shadow.allan.sum_sq_diff[k]),
            "\n");
      }
    }
  }
  return out;
}

class PostgresMigrateTest : public ::testing::Test {
 protected:
  void SetUp() override {
    sqlite_path_ = scratch_.File("registry.db");
    GYRO_ASSERT_OK_AND_ASSIGN(source_, OpenSqliteRegistry(sqlite_path_));
    GYRO_ASSERT_OK_AND_ASSIGN(target_uri_, PostgresCluster::Shared().NewDatabase());
  }
  void Fill() {
    for (int i = 0; i < 4; ++i) {
      NewModelVersion v =
          MakeVersion("G4-0001", std::string("model\0bytes", 11) + std::to_string(i));
      v.notes = std::string("notes with NUL \0 and \xff", 22);
      if (i > 0) v.parent_version = i;
      ASSERT_THAT(source_->PutVersion(v), IsOk());
    }
    ASSERT_THAT(source_->PutVersion(MakeVersion("G4-0002")), IsOk());
    ASSERT_THAT(source_->PutVersion(MakeVersion("G4-0003")), IsOk());
    ASSERT_THAT(source_->SetAlias("G4-0001", "production", 2, 0, "alice"), IsOk());
    ASSERT_THAT(source_->SetAlias("G4-0001", "candidate", 3, 0, "bob"), IsOk());
    ASSERT_THAT(source_->SetAlias("G4-0001", "production", 3, 2, "carol"), IsOk());
    ASSERT_THAT(source_->DeleteVersion("G4-0001", 4), IsOk());  // counter at 5
    ASSERT_THAT(source_->SetAlias("G4-0002", "production", 1, 0, "dave"), IsOk());
    ASSERT_THAT(source_->SetScaleFactor("G4-0001", 0.1 + 0.2, "erin"), IsOk());
    ASSERT_THAT(source_->SetScaleFactor("G4-0001", 1.0 / 3.0, "erin"), IsOk());
    StoredAlarm alarm;
    alarm.serial = "G4-0002";
    alarm.version = 1;
    alarm.raised = true;
    alarm.peer = "ipv4:127.0.0.1:7";
    alarm.at = absl::FromUnixSeconds(1700000000);
    alarm.evidence = "gain=0.3 z=5";
    ASSERT_THAT(source_->AppendAlarm(alarm), IsOk());
    alarm.raised = false;
    ASSERT_THAT(source_->AppendAlarm(alarm), IsOk());
    // A shadow comparison whose sums need every bit of a double.
    ShadowComparison c;
    c.serial = "G4-0001";
    c.primary_version = 3;
    c.shadow_version = 2;
    c.sample_period_s = 0.1 + 0.2;
    c.sums.samples = 1200;
    c.sums.primary = {.sum = 1.0 / 3.0, .sum_sq = 2.0 / 7.0, .flagged = 4, .allan = {}};
    c.sums.shadow = {.sum = -1e-300, .sum_sq = 5e-324, .flagged = 1, .allan = {}};
    for (std::size_t k = 0; k < 3; ++k) {
      c.sums.primary.allan.num_diffs[k] = c.sums.shadow.allan.num_diffs[k] = 100 >> k;
      c.sums.primary.allan.sum_sq_diff[k] = 1.0 / (3.0 + static_cast<double>(k));
      c.sums.shadow.allan.sum_sq_diff[k] = 1.0 / (7.0 + static_cast<double>(k));
    }
    ASSERT_THAT(source_->AddShadowComparison(c), IsOk());
  }

  ScratchDir scratch_;
  std::string sqlite_path_;
  std::string target_uri_;
  std::unique_ptr<ModelRegistry> source_;
};

TEST_F(PostgresMigrateTest, CopiesEveryRowWithMatchingChecksums) {
  Fill();
  GYRO_ASSERT_OK_AND_ASSIGN(MigrationReport report,
                            MigrateSqliteToPostgres(sqlite_path_, target_uri_));
  ASSERT_EQ(report.tables.size(), 8u);
  std::vector<std::int64_t> rows;
  for (const auto& t : report.tables) rows.push_back(t.rows);
  EXPECT_EQ(rows, (std::vector<std::int64_t>{3, 5, 3, 4, 2, 2, 1, 3}));
  for (const auto& t : report.tables) {
    SCOPED_TRACE(t.table);
    EXPECT_EQ(t.source_sha256.size(), 64u);
    EXPECT_EQ(t.source_sha256, t.target_sha256);
  }

  GYRO_ASSERT_OK_AND_ASSIGN(auto target, OpenPostgresRegistry(target_uri_));
  EXPECT_EQ(Dump(*target), Dump(*source_));
  EXPECT_THAT(target->CheckIntegrity(), IsOk());
  // The target continues where the source left off: the deleted 4 stays
  // retired, history ids keep growing.
  GYRO_ASSERT_OK_AND_ASSIGN(ModelVersionInfo next, target->PutVersion(MakeVersion("G4-0001")));
  EXPECT_EQ(next.version, 5);
  GYRO_ASSERT_OK_AND_ASSIGN(AliasEvent moved, target->SetAlias("G4-0001", "production", 5, 3, "x"));
  EXPECT_EQ(moved.id, 5);
}

TEST_F(PostgresMigrateTest, EmptySourceMigratesToAnEmptyRegistry) {
  GYRO_ASSERT_OK_AND_ASSIGN(MigrationReport report,
                            MigrateSqliteToPostgres(sqlite_path_, target_uri_));
  for (const auto& t : report.tables) EXPECT_EQ(t.rows, 0);
  GYRO_ASSERT_OK_AND_ASSIGN(auto target, OpenPostgresRegistry(target_uri_));
  GYRO_ASSERT_OK_AND_ASSIGN(ModelVersionInfo v, target->PutVersion(MakeVersion("G1")));
  EXPECT_EQ(v.version, 1);
}

TEST_F(PostgresMigrateTest, NonEmptyTargetIsRefusedAndLeftAlone) {
  Fill();
  {
    GYRO_ASSERT_OK_AND_ASSIGN(auto target, OpenPostgresRegistry(target_uri_));
    ASSERT_THAT(target->PutVersion(MakeVersion("OTHER")), IsOk());
  }
  EXPECT_THAT(MigrateSqliteToPostgres(sqlite_path_, target_uri_),
              StatusIs(absl::StatusCode::kFailedPrecondition,
                       ::testing::HasSubstr("already holds 1 gyros")));
  EXPECT_THAT(PostgresCluster::QueryText(target_uri_, "SELECT count(*) FROM model_versions"),
              IsOkAndHolds(std::string("1")));
}

TEST_F(PostgresMigrateTest, MissingOrForeignSourceIsRefused) {
  EXPECT_THAT(MigrateSqliteToPostgres(scratch_.File("none.db"), target_uri_),
              StatusIs(absl::StatusCode::kNotFound));
  const std::string foreign = scratch_.File("foreign.db");
  {
    SQLite::Database other(foreign, SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
    other.exec("PRAGMA application_id = 7; CREATE TABLE t (x INTEGER);");
  }
  EXPECT_THAT(MigrateSqliteToPostgres(foreign, target_uri_),
              StatusIs(absl::StatusCode::kFailedPrecondition));
}

}  // namespace
}  // namespace gyrocomp::testing
