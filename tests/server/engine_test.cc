// The engine without gRPC: model cache, worker pool, training jobs.

#include "server/engine/engine.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "core/model/model_codec.h"
#include "registry/sqlite_registry.h"
#include "server/engine/model_cache.h"
#include "server/engine/worker_pool.h"
#include "sim/fixtures/models.h"
#include "tests/server/test_server.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::IsOk;
using ::gyrocomp::testing::StatusIs;
using ::testing::HasSubstr;

std::int64_t Put(ModelRegistry& registry, const std::string& serial, std::uint64_t seed) {
  return testing::PutRandomModel(registry, serial, seed);
}

TEST(ModelCacheTest, HitsMissesAndEviction) {
  testing::TempDir dir;
  GYRO_ASSERT_OK_AND_ASSIGN(std::unique_ptr<ModelRegistry> registry,
                            OpenSqliteRegistry(dir.File("r.db")));
  for (std::uint64_t s = 1; s <= 3; ++s) Put(*registry, "GYRO-C", s);
  ModelCache cache(registry.get(), 2);
  GYRO_ASSERT_OK_AND_ASSIGN(auto v1, cache.Get("GYRO-C", 1));
  GYRO_ASSERT_OK_AND_ASSIGN(auto v1_again, cache.Get("GYRO-C", 1));
  EXPECT_EQ(v1.get(), v1_again.get());  // shared, not decoded twice
  GYRO_ASSERT_OK_AND_ASSIGN(auto v2, cache.Get("GYRO-C", 2));
  GYRO_ASSERT_OK_AND_ASSIGN(auto v1_touch, cache.Get("GYRO-C", 1));  // 1 is now newest
  GYRO_ASSERT_OK_AND_ASSIGN(auto v3, cache.Get("GYRO-C", 3));        // evicts 2
  EXPECT_EQ(cache.stats().size, 2u);
  EXPECT_EQ(cache.stats().hits, 2);
  EXPECT_EQ(cache.stats().misses, 3);
  GYRO_ASSERT_OK_AND_ASSIGN(auto v2_again, cache.Get("GYRO-C", 2));
  EXPECT_NE(v2.get(), v2_again.get());  // reloaded
  EXPECT_EQ(cache.stats().misses, 4);
  EXPECT_THAT(cache.Get("GYRO-C", 9), StatusIs(absl::StatusCode::kNotFound));
  EXPECT_THAT(cache.Get("NOPE", 1), StatusIs(absl::StatusCode::kNotFound));
}

// GetStored (GetModel's path) and Get (Compensate's) share the entries: a
// version loaded by either is a hit for both and is not read again, and
// Erase drops both.
TEST(ModelCacheTest, StoredVersionsShareTheEntriesOfDecodedModels) {
  testing::TempDir dir;
  GYRO_ASSERT_OK_AND_ASSIGN(std::unique_ptr<ModelRegistry> registry,
                            OpenSqliteRegistry(dir.File("r.db")));
  Put(*registry, "GYRO-S", 1);
  Put(*registry, "GYRO-S", 2);
  GYRO_ASSERT_OK_AND_ASSIGN(StoredModel expected, registry->GetVersion("GYRO-S", 1, true));
  ModelCache cache(registry.get(), 4);
  GYRO_ASSERT_OK_AND_ASSIGN(auto first, cache.GetStored("GYRO-S", 1));
  EXPECT_EQ(first->info.version, 1);
  EXPECT_EQ(first->model_bytes, expected.model_bytes);
  EXPECT_EQ(cache.stats().misses, 1);
  GYRO_ASSERT_OK_AND_ASSIGN(auto again, cache.GetStored("GYRO-S", 1));
  EXPECT_EQ(again.get(), first.get());  // not read again
  GYRO_ASSERT_OK_AND_ASSIGN(auto model, cache.Get("GYRO-S", 1));
  EXPECT_EQ(model->serial, "GYRO-S");
  EXPECT_EQ(cache.stats().hits, 2);
  EXPECT_EQ(cache.stats().misses, 1);
  // Loaded for a stream, then asked for by GetModel: a hit.
  ASSERT_THAT(cache.Get("GYRO-S", 2).status(), IsOk());
  GYRO_ASSERT_OK_AND_ASSIGN(auto second, cache.GetStored("GYRO-S", 2));
  EXPECT_EQ(second->info.version, 2);
  EXPECT_EQ(cache.stats().hits, 3);
  EXPECT_EQ(cache.stats().misses, 2);
  cache.Erase("GYRO-S", 1);
  ASSERT_THAT(cache.GetStored("GYRO-S", 1).status(), IsOk());
  EXPECT_EQ(cache.stats().misses, 3);
  EXPECT_THAT(cache.GetStored("GYRO-S", 9), StatusIs(absl::StatusCode::kNotFound));
  EXPECT_THAT(cache.GetStored("NOPE", 1), StatusIs(absl::StatusCode::kNotFound));
}

TEST(WorkerPoolTest, BoundedQueue) {
  WorkerPool pool(1, 1);
  std::atomic<bool> release{false};
  std::atomic<int> ran{0};
  auto blocker = [&] {
    while (!release.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    ++ran;
  };
  ASSERT_THAT(pool.Submit(blocker), IsOk());
  while (pool.running() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_THAT(pool.Submit(blocker), IsOk());  // waits in the one slot
  EXPECT_THAT(pool.Submit(blocker), StatusIs(absl::StatusCode::kResourceExhausted));
  release = true;
  pool.Shutdown();
  EXPECT_THAT(pool.Submit(blocker), StatusIs(absl::StatusCode::kUnavailable));
  while (pool.running() + pool.queued() > 0)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_EQ(ran.load(), 2);
}

TEST(EngineTest, TrainingJobStoresOnceAndReportsProgress) {
  testing::TempDir dir;
  GYRO_ASSERT_OK_AND_ASSIGN(std::unique_ptr<ModelRegistry> registry,
                            OpenSqliteRegistry(dir.File("r.db")));
  Engine engine(std::move(registry), EngineOptions{});
  TrainingSpec spec;
  spec.serial = "GYRO-ENG";
  spec.recipe_name = "linear";
  spec.set_alias = "candidate";
  spec.notes = "engine test";
  spec.actor = "tester";
  GYRO_ASSERT_OK_AND_ASSIGN(std::shared_ptr<TrainingJob> job,
                            engine.training().Start(spec, testing::SimRecords("GYRO-ENG", 2, 4)));
  while (!job->done()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_THAT(job->outcome(), IsOk());
  EXPECT_EQ(job->outcome()->info.version, 1);
  EXPECT_EQ(job->outcome()->alias_set, "candidate");
  EXPECT_TRUE(job->snapshot().done);
  GYRO_ASSERT_OK_AND_ASSIGN(
      ResolvedModel resolved,
      engine.models().LoadModel("GYRO-ENG", VersionSelection::Alias("candidate")));
  EXPECT_EQ(resolved.version, 1);
  EXPECT_EQ(resolved.model->serial, "GYRO-ENG");
  GYRO_ASSERT_OK_AND_ASSIGN(StoredModel stored,
                            engine.models().registry().GetVersion("GYRO-ENG", 1, false));
  EXPECT_EQ(stored.info.notes, "engine test");
  EXPECT_THAT(stored.info.report_json, HasSubstr("\"recipe\":\"linear\""));
}

TEST(EngineTest, CancelledJobStoresNothing) {
  testing::TempDir dir;
  GYRO_ASSERT_OK_AND_ASSIGN(std::unique_ptr<ModelRegistry> registry,
                            OpenSqliteRegistry(dir.File("r.db")));
  EngineOptions options;
  options.training_threads = 1;
  Engine engine(std::move(registry), options);
  TrainingSpec spec;
  spec.serial = "GYRO-ENG-C";
  spec.recipe_name = "paper";
  spec.recipe_options = {{"max_epochs", "100000"}, {"max_fail", "100000"}, {"min_grad", "0"}};
  GYRO_ASSERT_OK_AND_ASSIGN(std::shared_ptr<TrainingJob> job,
                            engine.training().Start(spec, testing::SimRecords("GYRO-ENG-C", 2, 4)));
  while (job->snapshot().progress.epoch == 0 && !job->done()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  job->Cancel();
  while (!job->done()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  EXPECT_THAT(job->outcome(), StatusIs(absl::StatusCode::kCancelled));
  EXPECT_THAT(engine.models().registry().ListModels("GYRO-ENG-C", {}),
              StatusIs(absl::StatusCode::kNotFound));
}

TEST(EngineTest, RejectsBadSpecsBeforeQueueing) {
  testing::TempDir dir;
  GYRO_ASSERT_OK_AND_ASSIGN(std::unique_ptr<ModelRegistry> registry,
                            OpenSqliteRegistry(dir.File("r.db")));
  Engine engine(std::move(registry), EngineOptions{});
  TrainingSpec spec;
  spec.serial = "GYRO-OK";
  EXPECT_THAT(engine.training().CheckSpec(spec), IsOk());
  spec.station_id = "bench\n7";
  EXPECT_THAT(engine.training().CheckSpec(spec),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("station_id")));
  spec.station_id = "";
  spec.notes = std::string(5000, 'n');
  EXPECT_THAT(engine.training().CheckSpec(spec),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("notes")));
  spec.notes = "";
  spec.recipe_options = {{"no_such_option", "1"}};
  EXPECT_THAT(engine.training().CheckSpec(spec), StatusIs(absl::StatusCode::kInvalidArgument));
  spec.recipe_options = {};
  spec.set_alias = "7up";
  EXPECT_THAT(engine.training().CheckSpec(spec), StatusIs(absl::StatusCode::kInvalidArgument));
}

}  // namespace
}  // namespace gyrocomp
