// What only the PostgreSQL backend has: opening and migrating a database,
// row locks and timeouts, connection loss, replicas racing on aliases, and
// the LISTEN / NOTIFY change feed.

#include "registry/postgres_registry.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "absl/strings/str_cat.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "registry/model_registry.h"
#include "registry/postgres_schema.h"
#include "registry/registry_change.h"
#include "tests/registry/registry_test_util.h"
#include "tests/testutil/postgres_cluster.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::testing {
namespace {

using ::testing::HasSubstr;

constexpr auto kPrecondition = absl::StatusCode::kFailedPrecondition;

std::string FreshDatabase() {
  absl::StatusOr<std::string> db = PostgresCluster::Shared().NewDatabase();
  EXPECT_THAT(db, IsOk());
  return db.ok() ? *db : "";
}

// Records what a change feed delivers, for the test thread to wait on.
class RecordingWatcher : public RegistryWatcher {
 public:
  void OnChange(const RegistryChange& change) override {
    std::lock_guard<std::mutex> lock(mu_);
    changes_.push_back(change);
    cv_.notify_all();
  }
  void OnFeedState(bool live) override {
    std::lock_guard<std::mutex> lock(mu_);
    states_.push_back(live);
    cv_.notify_all();
  }
  // Waits up to 10 s for the n-th change (1-based) and returns all so far.
  std::vector<RegistryChange> WaitForChanges(std::size_t n) {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait_for(lock, std::chrono::seconds(10), [&] { return changes_.size() >= n; });
    return changes_;
  }
  std::vector<bool> WaitForStates(std::size_t n) {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait_for(lock, std::chrono::seconds(20), [&] { return states_.size() >= n; });
    return states_;
  }

 private:
  std::mutex mu_;
  std::condition_variable cv_;
  std::vector<RegistryChange> changes_;
  std::vector<bool> states_;
};

TEST(PostgresOpenTest, CreatesTheSchemaAndIdentifiesIt) {
  const std::string db = FreshDatabase();
  ASSERT_THAT(OpenPostgresRegistry(db), IsOk());
  EXPECT_THAT(PostgresCluster::QueryText(db,
                                         "SELECT value FROM gyrocomp_meta WHERE key = "
                                         "'application'"),
              IsOkAndHolds(std::string("gyrocomp-registry")));
  EXPECT_THAT(PostgresCluster::QueryText(db,
                                         "SELECT value FROM gyrocomp_meta WHERE key = "
                                         "'schema_version'"),
              IsOkAndHolds(std::to_string(registry_internal::kPostgresSchemaVersion)));
}

TEST(PostgresOpenTest, TablesOfAnotherApplicationAreRefusedAndUntouched) {
  const std::string db = FreshDatabase();
  ASSERT_THAT(PostgresCluster::Exec(db, "CREATE TABLE gyros (x integer)"), IsOk());
  EXPECT_THAT(OpenPostgresRegistry(db),
              StatusIs(kPrecondition, HasSubstr("not a gyrocomp registry")));
  EXPECT_THAT(PostgresCluster::QueryText(db, "SELECT to_regclass('model_versions') IS NULL"),
              IsOkAndHolds(std::string("t")));
}

TEST(PostgresOpenTest, ForeignMetaAndNewerSchemaAreRefused) {
  const std::string db = FreshDatabase();
  {
    GYRO_ASSERT_OK_AND_ASSIGN(auto registry, OpenPostgresRegistry(db));
    ASSERT_THAT(registry->PutVersion(MakeVersion("G1")), IsOk());
  }
  const std::string newer = std::to_string(registry_internal::kPostgresSchemaVersion + 1);
  ASSERT_THAT(PostgresCluster::Exec(db, "UPDATE gyrocomp_meta SET value = '" + newer +
                                            "' WHERE key = 'schema_version'"),
              IsOk());
  EXPECT_THAT(OpenPostgresRegistry(db),
              StatusIs(kPrecondition, HasSubstr("schema version " + newer)));
  ASSERT_THAT(PostgresCluster::Exec(db,
                                    "UPDATE gyrocomp_meta SET value = 'x' "
                                    "WHERE key = 'application'"),
              IsOk());
  EXPECT_THAT(OpenPostgresRegistry(db), StatusIs(kPrecondition, HasSubstr("application \"x\"")));
}

TEST(PostgresOpenTest, BadLocationsAndOptions) {
  EXPECT_THAT(OpenPostgresRegistry(absl::StrCat(
                  "postgresql://postgres@127.0.0.1:", PostgresCluster::FreePort(), "/x")),
              StatusIs(absl::StatusCode::kUnavailable, HasSubstr("cannot connect")));
  EXPECT_THAT(OpenPostgresRegistry("postgresql://host:notaport/x"),
              StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(OpenPostgresRegistry(""), StatusIs(absl::StatusCode::kInvalidArgument));
  PostgresRegistryOptions options;
  options.max_retries = -1;
  EXPECT_THAT(OpenPostgresRegistry(FreshDatabase(), options),
              StatusIs(absl::StatusCode::kInvalidArgument));
}

TEST(PostgresOpenTest, ReplicasStartingTogetherMigrateOnce) {
  const std::string db = FreshDatabase();
  std::vector<std::thread> openers;
  std::atomic<int> failures{0};
  for (int i = 0; i < 6; ++i) {
    openers.emplace_back([&] {
      auto registry = OpenPostgresRegistry(db);
      if (!registry.ok()) {
        ADD_FAILURE() << registry.status();
        ++failures;
        return;
      }
      auto put = (*registry)->PutVersion(MakeVersion("G1"));
      if (!put.ok()) {
        ADD_FAILURE() << put.status();
        ++failures;
      }
    });
  }
  for (std::thread& t : openers) t.join();
  EXPECT_EQ(failures.load(), 0);
  GYRO_ASSERT_OK_AND_ASSIGN(auto registry, OpenPostgresRegistry(db));
  EXPECT_THAT(registry->Resolve("G1", "latest"), IsOkAndHolds(std::int64_t{6}));
}

class PostgresRegistryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    db_ = FreshDatabase();
    GYRO_ASSERT_OK_AND_ASSIGN(registry_, OpenPostgresRegistry(db_));
  }
  std::string db_;
  // Declared before registry_, so it outlives the registry and the change
  // feed thread that calls it (Watch's contract).
  RecordingWatcher watcher_;
  std::unique_ptr<ModelRegistry> registry_;
};

// A writer stuck behind another session's row lock gives up after the
// statement timeout with UNAVAILABLE, and consumes no version number.
TEST_F(PostgresRegistryTest, LockedGyroTimesOutUnavailable) {
  ASSERT_THAT(registry_->PutVersion(MakeVersion("G1")), IsOk());
  PostgresRegistryOptions options;
  options.statement_timeout_ms = 200;
  options.max_retries = 0;
  GYRO_ASSERT_OK_AND_ASSIGN(auto impatient, OpenPostgresRegistry(db_, options));
  PGconn* holder = PQconnectdb(db_.c_str());
  ASSERT_EQ(PQstatus(holder), CONNECTION_OK);
  PQclear(PQexec(holder, "BEGIN"));
  PQclear(PQexec(holder, "SELECT * FROM gyros WHERE serial = 'G1' FOR UPDATE"));
  EXPECT_THAT(impatient->PutVersion(MakeVersion("G1")),
              StatusIs(absl::StatusCode::kUnavailable, HasSubstr("put version")));
  EXPECT_THAT(impatient->SetAlias("G1", "prod", 1, 0, "me"),
              StatusIs(absl::StatusCode::kUnavailable));
  // Reads do not wait for the lock.
  EXPECT_THAT(impatient->Resolve("G1", "latest"), IsOkAndHolds(std::int64_t{1}));
  PQclear(PQexec(holder, "ROLLBACK"));
  PQfinish(holder);
  GYRO_ASSERT_OK_AND_ASSIGN(ModelVersionInfo info, impatient->PutVersion(MakeVersion("G1")));
  EXPECT_EQ(info.version, 2);
}

// Killing every server-side session of the pool (as a database failover
// would) costs no call: the next call reconnects.
TEST_F(PostgresRegistryTest, CallsSurviveTerminatedConnections) {
  ASSERT_THAT(registry_->PutVersion(MakeVersion("G1")), IsOk());
  ASSERT_THAT(registry_->Resolve("G1", "latest"), IsOk());
  ASSERT_THAT(PostgresCluster::Exec(db_,
                                    "SELECT pg_terminate_backend(pid) FROM pg_stat_activity "
                                    "WHERE application_name = 'gyrocomp'"),
              IsOk());
  EXPECT_THAT(registry_->Resolve("G1", "latest"), IsOkAndHolds(std::int64_t{1}));
  EXPECT_THAT(registry_->PutVersion(MakeVersion("G1")), IsOk());
  EXPECT_THAT(registry_->CheckIntegrity(), IsOk());
}

// Eight threads on two replicas race to move one alias forward with
// compare-and-set; every round exactly one wins and the history has one
// row per win.
TEST_F(PostgresRegistryTest, CompareAndSetRaceAcrossReplicasHasOneWinner) {
  GYRO_ASSERT_OK_AND_ASSIGN(auto other, OpenPostgresRegistry(db_));
  for (int i = 0; i < 10; ++i) {
    ASSERT_THAT(registry_->PutVersion(MakeVersion("G1")), IsOk());
  }
  ASSERT_THAT(registry_->SetAlias("G1", "prod", 1, 0, "init"), IsOk());
  std::atomic<int> wins{0};
  std::atomic<int> other_errors{0};
  for (std::int64_t from = 1; from < 10; ++from) {
    std::vector<std::thread> racers;
    for (int t = 0; t < 8; ++t) {
      racers.emplace_back([&, t] {
        ModelRegistry* r = t % 2 == 0 ? registry_.get() : other.get();
        auto moved = r->SetAlias("G1", "prod", from + 1, from, absl::StrCat("racer-", t));
        if (moved.ok()) {
          ++wins;
        } else if (moved.status().code() != kPrecondition) {
          ++other_errors;
        }
      });
    }
    for (std::thread& t : racers) t.join();
  }
  EXPECT_EQ(wins.load(), 9);
  EXPECT_EQ(other_errors.load(), 0);
  GYRO_ASSERT_OK_AND_ASSIGN(auto history, registry_->AliasHistory("G1", "prod"));
  ASSERT_EQ(history.size(), 10u);
  for (std::size_t i = 1; i < history.size(); ++i) {
    EXPECT_EQ(history[i].from_version, history[i - 1].to_version);
  }
  EXPECT_THAT(other->Resolve("G1", "prod"), IsOkAndHolds(std::int64_t{10}));
}

// The watched instance's own writes reach its watcher before the call
// returns (read-your-writes on the replica that wrote).
TEST_F(PostgresRegistryTest, OwnWritesReachTheWatcherBeforeReturning) {
  RecordingWatcher& watcher = watcher_;
  ASSERT_THAT(registry_->Watch(&watcher), IsOk());
  ASSERT_THAT(registry_->PutVersion(MakeVersion("G1")), IsOk());
  ASSERT_THAT(registry_->SetAlias("G1", "prod", 1, 0, "me"), IsOk());
  const std::vector<RegistryChange> seen = watcher.WaitForChanges(0);
  ASSERT_GE(seen.size(), 2u);
  EXPECT_THAT(seen, ::testing::Contains(
                        RegistryChange{RegistryChange::Kind::kAliasMoved, "G1", "prod", 1}));
}

TEST_F(PostgresRegistryTest, IntegrityCheckReportsBrokenInvariants) {
  ASSERT_THAT(registry_->PutVersion(MakeVersion("G1", "abc")), IsOk());
  EXPECT_THAT(registry_->CheckIntegrity(), IsOk());
  ASSERT_THAT(PostgresCluster::Exec(db_, "UPDATE model_versions SET size = 99"), IsOk());
  EXPECT_THAT(registry_->CheckIntegrity(),
              StatusIs(absl::StatusCode::kDataLoss, HasSubstr("model size differs")));
}

TEST_F(PostgresRegistryTest, SchemaRefusesDeletingAnAliasedVersion) {
  ASSERT_THAT(registry_->PutVersion(MakeVersion("G1")), IsOk());
  ASSERT_THAT(registry_->SetAlias("G1", "prod", 1, 0, "me"), IsOk());
  EXPECT_THAT(PostgresCluster::Exec(db_, "DELETE FROM model_versions"),
              StatusIs(absl::StatusCode::kInternal, HasSubstr("foreign key")));
}

// Another replica's committed writes arrive at the watcher in commit
// order; a rolled-back write sends nothing.
TEST_F(PostgresRegistryTest, WatchDeliversCommittedChangesOfEveryReplica) {
  RecordingWatcher& watcher = watcher_;
  ASSERT_THAT(registry_->Watch(&watcher), IsOk());
  EXPECT_THAT(registry_->Watch(&watcher), StatusIs(kPrecondition));
  ASSERT_THAT(watcher.WaitForStates(1), ::testing::ElementsAre(true));
  GYRO_ASSERT_OK_AND_ASSIGN(auto other, OpenPostgresRegistry(db_));

  // Rolled back (the history insert fails): no notification.
  ASSERT_THAT(PostgresCluster::Exec(db_,
                                    "CREATE FUNCTION refuse() RETURNS trigger LANGUAGE plpgsql "
                                    "AS $$ BEGIN RAISE EXCEPTION 'refused'; END $$; "
                                    "CREATE TRIGGER refuse BEFORE INSERT ON alias_history "
                                    "FOR EACH ROW EXECUTE FUNCTION refuse()"),
              IsOk());
  NewModelVersion refused = MakeVersion("G1");
  refused.set_alias = "prod";
  ASSERT_THAT(other->PutVersion(refused), StatusIs(kPrecondition));
  ASSERT_THAT(PostgresCluster::Exec(db_, "DROP TRIGGER refuse ON alias_history"), IsOk());

  NewModelVersion v = MakeVersion("G1");
  v.set_alias = "prod";
  ASSERT_THAT(other->PutVersion(v), IsOk());
  ASSERT_THAT(other->PutVersion(MakeVersion("G1")), IsOk());
  ASSERT_THAT(other->SetAlias("G1", "cand", 2, 0, "me"), IsOk());
  ASSERT_THAT(other->SetAlias("G1", "prod", 2, 1, "me"), IsOk());
  ASSERT_THAT(other->DeleteVersion("G1", 1), IsOk());
  using Kind = RegistryChange::Kind;
  const std::vector<RegistryChange> expected = {
      {Kind::kVersionAdded, "G1", "", 1},   {Kind::kAliasMoved, "G1", "prod", 1},
      {Kind::kVersionAdded, "G1", "", 2},   {Kind::kAliasMoved, "G1", "cand", 2},
      {Kind::kAliasMoved, "G1", "prod", 2}, {Kind::kVersionDeleted, "G1", "", 1},
  };
  EXPECT_EQ(watcher.WaitForChanges(expected.size()), expected);
}

// The feed says when it lost its connection and when it listens again, and
// delivers the changes made after that.
TEST_F(PostgresRegistryTest, WatchReportsLossAndRecovery) {
  RecordingWatcher& watcher = watcher_;
  ASSERT_THAT(registry_->Watch(&watcher), IsOk());
  ASSERT_THAT(watcher.WaitForStates(1), ::testing::ElementsAre(true));
  ASSERT_THAT(PostgresCluster::Exec(db_,
                                    "SELECT pg_terminate_backend(pid) FROM pg_stat_activity "
                                    "WHERE query LIKE 'LISTEN%'"),
              IsOk());
  ASSERT_THAT(watcher.WaitForStates(3), ::testing::ElementsAre(true, false, true));
  GYRO_ASSERT_OK_AND_ASSIGN(auto other, OpenPostgresRegistry(db_));
  ASSERT_THAT(other->PutVersion(MakeVersion("G7")), IsOk());
  EXPECT_THAT(watcher.WaitForChanges(1), ::testing::ElementsAre(RegistryChange{
                                             RegistryChange::Kind::kVersionAdded, "G7", "", 1}));
}

}  // namespace
}  // namespace gyrocomp::testing
