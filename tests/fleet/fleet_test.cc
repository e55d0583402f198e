// Three gyrocomp-server replicas sharing one PostgreSQL registry (started by
// hand on 127.0.0.1), under a load of trainings and Compensate streams
// spread over them with round-robin load balancing. One replica is killed
// (SIGKILL) mid-run: the registry stays intact, no acknowledged version is
// lost, versions stay distinct and consecutive, the survivors keep serving
// and the clients move over. Also measures how fast an alias move on one
// replica reaches new streams on another (printed; see docs/SCALE_OUT.md).

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "client/client.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "local/sample_batch.h"
#include "registry/postgres_registry.h"
#include "tests/client/remote/test_data.h"
#include "tests/fleet/fleet_client.h"
#include "tests/testutil/postgres_cluster.h"
#include "tests/testutil/server_process.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::testing {
namespace {

using ::testing::HasSubstr;

constexpr int kReplicas = 3;
const char* const kSerials[] = {"FLEET-A", "FLEET-B"};

TrainSpec LinearSpec(const std::string& serial, int seed) {
  TrainSpec spec;
  spec.serial = serial;
  spec.recipe = "linear";
  spec.recipe_options = {{"seed", std::to_string(seed)}};
  spec.station_id = "fleet-bench";
  spec.set_alias = "candidate";
  return spec;
}

constexpr int kBatchSamples = 100;  // several batches per record

// Streams `records` through Compensate streams on `client`, batch by batch;
// when a stream breaks, checks the message, opens a new one (another
// replica) and resumes from the first record not answered in full.
// Returns how many times it had to move over; records_done counts
// records compensated in full.
int CompensateWithResume(Client& client, const std::string& serial,
                         const std::vector<Record>& records, std::atomic<int>* records_done,
                         std::atomic<int>* failures, absl::Duration pause = absl::ZeroDuration()) {
  int moves = 0;
  std::size_t next = 0;
  while (next < records.size() && moves < 20) {
    auto stream = client.OpenCompensateStream(serial, ModelSelector::Latest());
    if (!stream.ok()) {
      ++moves;
      absl::SleepFor(absl::Milliseconds(100));
      continue;
    }
    bool broke = false;
    const std::size_t first = next;  // record 0 of this stream
    for (std::size_t r = first; r < records.size() && !broke; ++r) {
      const auto batches =
          SplitRecord(records[r], static_cast<std::uint32_t>(r - first), kBatchSamples);
      for (const SampleBatch& batch : batches) {
        absl::StatusOr<CompensatedBatch> out = (*stream)->Process(batch);
        if (!out.ok()) {
          if (absl::IsUnavailable(out.status()) &&
              absl::StrContains(out.status().message(), "broke")) {
            broke = true;
          } else {
            ADD_FAILURE() << out.status();
            ++*failures;
            return moves;
          }
          break;
        }
        if (out->size() != batch.size()) ++*failures;
        absl::SleepFor(pause);
      }
      if (!broke) {
        ++next;
        ++*records_done;
      }
    }
    if (broke) {
      ++moves;
    } else if (absl::Status finished = (*stream)->Finish(); !finished.ok()) {
      // Every batch was answered, so the output is complete; the server
      // may still have died before the stream's end reached the client.
      EXPECT_TRUE(absl::IsUnavailable(finished) && absl::StrContains(finished.message(), "broke"))
          << finished;
    }
  }
  return moves;
}

TEST(PostgresFleetTest, ThreeReplicasSurviveLosingOne) {
  GYRO_ASSERT_OK_AND_ASSIGN(std::string db, PostgresCluster::Shared().NewDatabase());
  std::vector<std::unique_ptr<ServerProcess>> servers;
  std::vector<std::string> addresses;
  for (int i = 0; i < kReplicas; ++i) {
    ServerProcess::Options options;
    options.registry_path = db;
    GYRO_ASSERT_OK_AND_ASSIGN(auto server, ServerProcess::Start(options));
    addresses.push_back(server->address());
    servers.push_back(std::move(server));
  }
  // Start-up records simulated for each serial, to train on and stream.
  std::map<std::string, std::vector<Record>> records;
  for (const char* serial : kSerials) {
    records[serial] = StartupRecords(serial, 3);
    ASSERT_EQ(records[serial].size(), 3u);
  }
  {
    auto seed = FleetClient(addresses, true, kBatchSamples);
    for (const char* serial : kSerials) {
      ASSERT_THAT(seed->Train(LinearSpec(serial, 1), records[serial]), IsOk());
    }
  }

  // The load: trainers and streamers on round-robin clients.
  std::mutex mu;
  std::map<std::string, std::set<std::int64_t>> acknowledged;
  std::atomic<int> trainings_done{0};
  std::atomic<int> unavailable_trainings{0};
  std::atomic<int> records_done{0};
  std::atomic<int> failures{0};
  std::atomic<int> moves{0};
  std::vector<std::thread> load;
  for (int t = 0; t < 3; ++t) {
    load.emplace_back([&, t] {
      auto client = FleetClient(addresses, true, kBatchSamples);
      for (int k = 0; k < 5; ++k) {
        const std::string serial = kSerials[(t + k) % 2];
        auto trained = client->Train(LinearSpec(serial, 10 * t + k + 2), records[serial]);
        if (trained.ok()) {
          std::lock_guard<std::mutex> lock(mu);
          EXPECT_TRUE(acknowledged[serial].insert(trained->version).second)
              << serial << " version " << trained->version << " twice";
          ++trainings_done;
        } else if (absl::IsUnavailable(trained.status())) {
          ++unavailable_trainings;  // its replica died: not acknowledged
        } else {
          ADD_FAILURE() << trained.status();
        }
      }
    });
  }
  for (int t = 0; t < 3; ++t) {
    load.emplace_back([&, t] {
      auto client = FleetClient(addresses, true, kBatchSamples);
      for (int k = 0; k < 6; ++k) {
        moves += CompensateWithResume(*client, kSerials[(t + k) % 2],
                                      records[kSerials[(t + k) % 2]], &records_done, &failures);
      }
    });
  }
  // A bench on a failover client (no round robin): it prefers the first
  // address, replica 0, so its stream is there when replica 0 dies, and it
  // must move over to a survivor and resume.
  std::atomic<bool> killed{false};
  std::atomic<int> failover_moves{0};
  std::atomic<int> failover_records{0};
  load.emplace_back([&] {
    auto client = FleetClient(addresses, false, kBatchSamples);
    bool last_pass = false;
    while (!last_pass) {
      last_pass = killed.load();
      failover_moves += CompensateWithResume(*client, "FLEET-A", records["FLEET-A"],
                                             &failover_records, &failures, absl::Milliseconds(5));
    }
  });
  // Kill replica 0 once the load is well under way.
  const absl::Time give_up = absl::Now() + absl::Seconds(120);
  while ((trainings_done.load() < 3 || failover_records.load() < 1) && absl::Now() < give_up) {
    absl::SleepFor(absl::Milliseconds(20));
  }
  servers[0]->Stop(/*hard=*/true);
  const int failover_records_at_kill = failover_records.load();
  killed = true;
  for (std::thread& t : load) t.join();
  std::printf("failover bench: %d records (%d before the kill), %d move-overs\n",
              failover_records.load(), failover_records_at_kill, failover_moves.load());
  // It kept compensating after replica 0 died: either its stream broke and
  // resumed on a survivor (a move-over), or the kill fell between two of
  // its streams and the next one opened on a survivor straight away.
  EXPECT_GT(failover_records.load(), failover_records_at_kill);
  std::printf(
      "fleet: %d trainings acknowledged, %d lost with the replica, "
      "%d records compensated, %d stream move-overs\n",
      trainings_done.load(), unavailable_trainings.load(), records_done.load(), moves.load());
  EXPECT_EQ(failures.load(), 0);
  EXPECT_EQ(records_done.load(), 3 * 6 * 3);  // every record, resumed or not
  EXPECT_GE(trainings_done.load(), 3);

  // Nothing acknowledged is lost; versions are distinct and consecutive.
  const std::vector<std::string> survivors = {addresses[1], addresses[2]};
  auto check = FleetClient(survivors, false, kBatchSamples);
  for (const char* serial : kSerials) {
    GYRO_ASSERT_OK_AND_ASSIGN(std::vector<ModelInfo> models, check->ListAllModels(serial));
    std::vector<std::int64_t> versions;
    for (const ModelInfo& m : models) versions.push_back(m.version);
    std::sort(versions.begin(), versions.end());
    for (std::size_t i = 0; i < versions.size(); ++i) {
      EXPECT_EQ(versions[i], static_cast<std::int64_t>(i + 1)) << serial;
    }
    for (std::int64_t v : acknowledged[serial]) {
      EXPECT_THAT(check->GetModel(serial, ModelSelector::Version(v), true), IsOk())
          << serial << " version " << v;
    }
  }
  GYRO_ASSERT_OK_AND_ASSIGN(auto registry, OpenPostgresRegistry(db));
  EXPECT_THAT(registry->CheckIntegrity(), IsOk());

  // Each survivor still trains and compensates on its own.
  for (const std::string& address : survivors) {
    auto one = FleetClient({address}, false, kBatchSamples);
    GYRO_ASSERT_OK_AND_ASSIGN(TrainResult trained,
                              one->Train(LinearSpec("FLEET-A", 99), records["FLEET-A"]));
    CompensateStreamInfo info;
    ASSERT_THAT(
        one->CompensateRecord("FLEET-A", ModelSelector::Latest(), records["FLEET-A"][0], &info),
        IsOk());
    EXPECT_EQ(info.version, trained.version);
  }

  // Propagation: move "production" through replica 1 and time until a new
  // stream on replica 2 serves the new version.
  auto mover = FleetClient({addresses[1]}, false, kBatchSamples);
  auto watcher = FleetClient({addresses[2]}, false, kBatchSamples);
  GYRO_ASSERT_OK_AND_ASSIGN(std::vector<ModelInfo> versions, check->ListAllModels("FLEET-A"));
  ASSERT_GE(versions.size(), 2u);
  std::vector<double> propagation_ms;
  int most_streams = 0;  // streams opened on replica 2 until one followed
  for (int round = 0; round < 10; ++round) {
    const std::int64_t target = versions[round % 2].version;
    // Warm replica 2's caches on the current production version first.
    (void)watcher->CompensateRecord("FLEET-A", ModelSelector::Production(), records["FLEET-A"][0]);
    ASSERT_THAT(mover->SetAlias("FLEET-A", "production", target), IsOk());
    const absl::Time moved = absl::Now();
    for (int streams = 1;; ++streams) {
      auto stream = watcher->OpenCompensateStream("FLEET-A");
      ASSERT_THAT(stream, IsOk());
      most_streams = std::max(most_streams, streams);
      if ((*stream)->info().version == target) break;
      ASSERT_LT(absl::Now() - moved, absl::Seconds(10))
          << "replica 2 never saw production move to " << target;
    }
    propagation_ms.push_back(absl::ToDoubleMilliseconds(absl::Now() - moved));
  }
  std::sort(propagation_ms.begin(), propagation_ms.end());
  std::printf(
      "alias propagation replica 1 -> replica 2 over %zu moves: "
      "min %.2f ms, median %.2f ms, max %.2f ms; at most %d stream(s) "
      "opened until one served the new version\n",
      propagation_ms.size(), propagation_ms.front(), propagation_ms[propagation_ms.size() / 2],
      propagation_ms.back(), most_streams);
}

}  // namespace
}  // namespace gyrocomp::testing
