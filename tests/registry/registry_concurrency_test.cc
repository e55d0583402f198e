// Concurrent writers: threads of one registry, two registries on one store
// (two replicas), and two processes, on both backends; busy SQLite stores;
// reads during a write.

#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <memory>
#include <numeric>
#include <string>
#include <thread>
#include <vector>

#include "SQLiteCpp/Database.h"
#include "SQLiteCpp/Transaction.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "registry/model_registry.h"
#include "registry/sqlite_registry.h"
#include "tests/registry/registry_test_util.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::testing {
namespace {

using ::testing::HasSubstr;

// Runs `threads` threads, each putting `puts_per_thread` versions of
// `serial` into one of `registries` (round robin), and returns the versions
// handed out. Failed puts are recorded as 0.
std::vector<std::int64_t> PutConcurrently(const std::vector<ModelRegistry*>& registries,
                                          const std::string& serial, int threads,
                                          int puts_per_thread) {
  std::vector<std::vector<std::int64_t>> per_thread(threads);
  std::vector<std::thread> workers;
  for (int t = 0; t < threads; ++t) {
    workers.emplace_back([&, t] {
      ModelRegistry* registry = registries[t % registries.size()];
      for (int i = 0; i < puts_per_thread; ++i) {
        NewModelVersion v = MakeVersion(serial, "model from thread " + std::to_string(t));
        auto info = registry->PutVersion(v);
        per_thread[t].push_back(info.ok() ? info->version : 0);
        if (!info.ok()) ADD_FAILURE() << info.status();
      }
    });
  }
  for (std::thread& w : workers) w.join();
  std::vector<std::int64_t> all;
  for (const auto& v : per_thread) all.insert(all.end(), v.begin(), v.end());
  return all;
}

std::vector<std::int64_t> OneTo(int n) {
  std::vector<std::int64_t> v(n);
  std::iota(v.begin(), v.end(), 1);
  return v;
}

void ExpectVersionsOneTo(std::vector<std::int64_t> versions, int n) {
  std::sort(versions.begin(), versions.end());
  EXPECT_EQ(versions, OneTo(n));
}

TEST_P(RegistryTest, EightThreadsTimesTenPutsGetDistinctConsecutiveVersions) {
  ExpectVersionsOneTo(PutConcurrently({registry_.get()}, "G1", 8, 10), 80);
  GYRO_ASSERT_OK_AND_ASSIGN(Page<GyroInfo> gyros, registry_->ListGyros({}));
  ASSERT_EQ(gyros.items.size(), 1u);
  EXPECT_EQ(gyros.items[0].num_versions, 80);
  EXPECT_EQ(gyros.items[0].latest_version, 80);
  EXPECT_THAT(registry_->CheckIntegrity(), IsOk());
}

TEST_P(RegistryTest, TwoRegistriesOnOneFileShareTheCounter) {
  GYRO_ASSERT_OK_AND_ASSIGN(auto other, store_.Open());
  ExpectVersionsOneTo(PutConcurrently({registry_.get(), other.get()}, "G1", 8, 10), 80);
  GYRO_ASSERT_OK_AND_ASSIGN(std::int64_t latest, other->Resolve("G1", "latest"));
  EXPECT_EQ(latest, 80);
}

// One registry per thread: eight writers contend on the store's own
// locking alone.
TEST_P(RegistryTest, EightRegistriesOnOneFileShareTheCounter) {
  std::vector<std::unique_ptr<ModelRegistry>> owned;
  std::vector<ModelRegistry*> registries;
  for (int i = 0; i < 8; ++i) {
    GYRO_ASSERT_OK_AND_ASSIGN(auto r, store_.Open());
    registries.push_back(r.get());
    owned.push_back(std::move(r));
  }
  ExpectVersionsOneTo(PutConcurrently(registries, "G1", 8, 10), 80);
  EXPECT_THAT(registry_->CheckIntegrity(), IsOk());
}

// Real processes: the child and the parent each open their own registry and
// put concurrently.
TEST_P(RegistryTest, TwoProcessesGetDistinctConsecutiveVersions) {
  constexpr int kPutsPerProcess = 25;
  registry_.reset();  // no connection crosses fork()
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    int failures = 0;
    auto registry = store_.Open();
    if (!registry.ok()) ::_exit(2);
    for (int i = 0; i < kPutsPerProcess; ++i) {
      if (!(*registry)->PutVersion(MakeVersion("G1", "child")).ok()) {
        ++failures;
      }
    }
    ::_exit(failures == 0 ? 0 : 1);
  }
  GYRO_ASSERT_OK_AND_ASSIGN(auto registry, store_.Open());
  for (int i = 0; i < kPutsPerProcess; ++i) {
    EXPECT_THAT(registry->PutVersion(MakeVersion("G1", "parent")), IsOk());
  }
  int wait_status = 0;
  ASSERT_EQ(::waitpid(child, &wait_status, 0), child);
  ASSERT_TRUE(WIFEXITED(wait_status));
  EXPECT_EQ(WEXITSTATUS(wait_status), 0);

  std::vector<std::int64_t> versions;
  int from_child = 0;
  PageRequest request{0, ""};
  do {
    GYRO_ASSERT_OK_AND_ASSIGN(Page<ModelVersionInfo> page, registry->ListModels("G1", request));
    for (const ModelVersionInfo& m : page.items) versions.push_back(m.version);
    request.page_token = page.next_page_token;
  } while (!request.page_token.empty());
  for (std::int64_t v : versions) {
    GYRO_ASSERT_OK_AND_ASSIGN(StoredModel m, registry->GetVersion("G1", v, true));
    if (m.model_bytes == "child") ++from_child;
  }
  ExpectVersionsOneTo(versions, 2 * kPutsPerProcess);
  EXPECT_EQ(from_child, kPutsPerProcess);
}

TEST_F(SqliteRegistryTest, WriteStaysBusyIsUnavailable) {
  RegistryOptions options;
  options.busy_timeout_ms = 20;
  options.max_busy_retries = 1;
  GYRO_ASSERT_OK_AND_ASSIGN(auto impatient, OpenSqliteRegistry(db_path_, options));
  SQLite::Database holder(db_path_, SQLite::OPEN_READWRITE);
  {
    SQLite::Transaction lock(holder, SQLite::TransactionBehavior::IMMEDIATE);
    EXPECT_THAT(impatient->PutVersion(MakeVersion("G1")),
                StatusIs(absl::StatusCode::kUnavailable, HasSubstr("put version")));
  }  // rolled back: the lock is released
  GYRO_ASSERT_OK_AND_ASSIGN(ModelVersionInfo info, impatient->PutVersion(MakeVersion("G1")));
  EXPECT_EQ(info.version, 1);  // the busy attempt consumed nothing
}

TEST_F(SqliteRegistryTest, ReadsAreNotBlockedByAnOpenWriteTransaction) {
  ASSERT_EQ(Put("G1", "v1"), 1);
  SQLite::Database writer(db_path_, SQLite::OPEN_READWRITE);
  SQLite::Transaction tx(writer, SQLite::TransactionBehavior::IMMEDIATE);
  writer.exec("UPDATE gyros SET next_version = next_version + 100");
  // WAL: readers see the last committed state while the write is pending.
  GYRO_ASSERT_OK_AND_ASSIGN(StoredModel got, registry_->GetVersion("G1", 1, true));
  EXPECT_EQ(got.model_bytes, "v1");
  GYRO_ASSERT_OK_AND_ASSIGN(Page<GyroInfo> gyros, registry_->ListGyros({}));
  EXPECT_EQ(gyros.items.size(), 1u);
}

TEST_P(RegistryTest, ReadersRunWhileWritersPut) {
  ASSERT_EQ(Put("G1"), 1);
  std::atomic<bool> done{false};
  std::atomic<int> read_failures{0};
  std::vector<std::thread> readers;
  for (int r = 0; r < 3; ++r) {
    readers.emplace_back([&] {
      std::int64_t last = 0;
      while (!done.load()) {
        auto latest = registry_->Resolve("G1", "latest");
        // Versions only grow: a reader never sees the count go back.
        if (!latest.ok() || *latest < last) ++read_failures;
        if (latest.ok()) last = *latest;
      }
    });
  }
  std::vector<std::int64_t> versions = PutConcurrently({registry_.get()}, "G1", 4, 10);
  done = true;
  for (std::thread& r : readers) r.join();
  versions.push_back(1);
  ExpectVersionsOneTo(versions, 41);
  EXPECT_EQ(read_failures.load(), 0);
}

}  // namespace
}  // namespace gyrocomp::testing
