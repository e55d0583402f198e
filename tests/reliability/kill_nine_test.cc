// kill -9 of the real gyrocomp-server in the middle of 20 concurrent
// trainings and alias moves, 20 rounds on one registry, each killed soon
// after its first acknowledged version. After each kill:
// the store passes its integrity check, every version a client was told
// about is there with its data fingerprint and decodes, every stored
// version is whole (decodes, consecutive numbers), every acknowledged alias
// move is in the history, and the history agrees with the aliases.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <atomic>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <thread>

#include "absl/strings/str_cat.h"
#include "core/model/model_codec.h"
#include "registry/sqlite_registry.h"
#include "tests/server/test_server.h"
#include "tests/testutil/server_process.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::testing {
namespace {

constexpr int kRounds = 20;
constexpr int kTrainings = 20;
constexpr int kAliasMovers = 4;
const char* const kSerials[] = {"KILL-A", "KILL-B", "KILL-C", "KILL-D"};

// What clients were told, across all rounds.
struct Acknowledged {
  std::mutex mu;
  std::map<std::pair<std::string, std::int64_t>, std::string> versions;  // -> fingerprint
  std::set<std::int64_t> alias_event_ids;
};

void TrainOne(const std::shared_ptr<grpc::Channel>& channel, const std::string& serial,
              const std::vector<v1::SampleBatch>& batches, int seed, Acknowledged* acked) {
  auto stub = v1::Compensation::NewStub(channel);
  v1::TrainSpec spec = LinearSpec(serial);
  (*spec.mutable_recipe_options())["seed"] = std::to_string(seed);
  if (seed % 3 == 0) spec.set_set_alias("candidate");
  TrainCall call = Train(*stub, spec, batches);
  if (call.status.ok() && call.has_result) {
    std::lock_guard<std::mutex> lock(acked->mu);
    acked->versions[{serial, call.result.version()}] = call.result.data_fingerprint();
  }
}

// Moves "production" of `serial` to the newest version the client knows
// of, with compare-and-set on what it last saw, until the server dies.
void MoveAliases(const std::shared_ptr<grpc::Channel>& channel, const std::string& serial,
                 Acknowledged* acked, const std::atomic<bool>* stop) {
  auto stub = v1::Registry::NewStub(channel);
  while (!stop->load()) {
    std::int64_t target = 0;
    {
      std::lock_guard<std::mutex> lock(acked->mu);
      for (const auto& [key, fingerprint] : acked->versions) {
        if (key.first == serial) target = std::max(target, key.second);
      }
    }
    if (target == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      continue;
    }
    grpc::ClientContext get_context;
    get_context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
    v1::ListAliasesRequest list;
    list.set_serial(serial);
    v1::ListAliasesResponse aliases;
    if (!stub->ListAliases(&get_context, list, &aliases).ok()) return;
    std::int64_t current = 0;
    for (const v1::AliasInfo& a : aliases.aliases()) {
      if (a.alias() == "production") current = a.version();
    }
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
    v1::SetAliasRequest request;
    request.set_serial(serial);
    request.set_alias("production");
    request.set_version(current == target && target > 1 ? target - 1 : target);
    request.mutable_expected_version()->set_value(current);
    v1::SetAliasResponse response;
    const grpc::Status s = stub->SetAlias(&context, request, &response);
    if (s.error_code() == grpc::StatusCode::UNAVAILABLE) return;
    if (s.ok()) {
      std::lock_guard<std::mutex> lock(acked->mu);
      acked->alias_event_ids.insert(response.event().id());
    }
  }
}

void CheckRegistry(const std::string& path, Acknowledged* acked, int round) {
  SCOPED_TRACE(absl::StrCat("after round ", round));
  GYRO_ASSERT_OK_AND_ASSIGN(std::unique_ptr<ModelRegistry> registry, OpenSqliteRegistry(path));
  ASSERT_TRUE(registry->CheckIntegrity().ok());
  std::lock_guard<std::mutex> lock(acked->mu);
  for (const auto& [key, fingerprint] : acked->versions) {
    absl::StatusOr<StoredModel> stored = registry->GetVersion(key.first, key.second, true);
    ASSERT_TRUE(stored.ok()) << key.first << " version " << key.second << ": " << stored.status();
    EXPECT_EQ(stored->info.data_fingerprint, fingerprint);
  }
  std::set<std::int64_t> history_ids;
  for (const char* serial : kSerials) {
    absl::StatusOr<Page<ModelVersionInfo>> models = registry->ListModels(serial, {1000, ""});
    if (absl::IsNotFound(models.status())) continue;
    ASSERT_TRUE(models.ok()) << models.status();
    // Whole versions only, numbered 1..n with no gap (nothing is deleted).
    const auto n = static_cast<std::int64_t>(models->items.size());
    for (std::size_t i = 0; i < models->items.size(); ++i) {
      const ModelVersionInfo& info = models->items[i];
      EXPECT_EQ(info.version, n - static_cast<std::int64_t>(i));
      GYRO_ASSERT_OK_AND_ASSIGN(StoredModel stored,
                                registry->GetVersion(serial, info.version, true));
      EXPECT_FALSE(stored.info.data_fingerprint.empty());
      absl::StatusOr<Model> model = DecodeModel(stored.model_bytes);
      EXPECT_TRUE(model.ok()) << serial << " version " << info.version << ": " << model.status();
    }
    // Each alias is where its last history event put it, and each event
    // starts where the previous one of that alias ended.
    GYRO_ASSERT_OK_AND_ASSIGN(std::vector<AliasInfo> aliases, registry->ListAliases(serial));
    GYRO_ASSERT_OK_AND_ASSIGN(std::vector<AliasEvent> events, registry->AliasHistory(serial, ""));
    std::map<std::string, std::optional<std::int64_t>> replayed;
    for (const AliasEvent& e : events) {
      history_ids.insert(e.id);
      auto it = replayed.find(e.alias);
      if (it != replayed.end()) {
        EXPECT_EQ(e.from_version, it->second) << serial << " " << e.alias << " event " << e.id;
      }
      replayed[e.alias] = e.to_version;
    }
    for (const AliasInfo& a : aliases) {
      ASSERT_TRUE(replayed.count(a.alias)) << serial << " " << a.alias;
      EXPECT_EQ(replayed[a.alias], std::optional<std::int64_t>(a.version));
    }
  }
  for (std::int64_t id : acked->alias_event_ids) {
    EXPECT_TRUE(history_ids.count(id)) << "acknowledged alias event " << id << " is missing";
  }
}

TEST(KillNineTest, TwentyRoundsOfKillsDuringTrainingsAndAliasMovesLoseNothing) {
  TempDir dir;
  const std::string registry = dir.File("registry.db");
  std::vector<std::vector<v1::SampleBatch>> data;
  for (const char* serial : kSerials)
    data.push_back(RecordsToBatches(SimRecords(serial, 2, 3), 300));
  Acknowledged acked;
  std::mt19937 rng(20261214);
  std::uniform_int_distribution<int> kill_after_ms(0, 100);
  int acknowledged_versions = 0;
  for (int round = 1; round <= kRounds; ++round) {
    ServerProcess server(dir, absl::StrCat("r", round),
                         {"--training-queue", "64", "--training-threads", "2"}, registry);
    ASSERT_TRUE(server.running()) << "see " << dir.path();
    std::atomic<bool> stop{false};
    std::vector<std::thread> clients;
    for (int t = 0; t < kTrainings; ++t) {
      const std::size_t s = static_cast<std::size_t>(t) % std::size(kSerials);
      clients.emplace_back(TrainOne, server.Channel(), kSerials[s], std::cref(data[s]),
                           round * 100 + t, &acked);
    }
    for (int m = 0; m < kAliasMovers; ++m) {
      clients.emplace_back(MoveAliases, server.Channel(), kSerials[m], &acked, &stop);
    }
    // The kill comes 0-100 ms after the round's first acknowledged
    // version, so every round does real work however fast the build is
    // (sanitizers), with most of its trainings still queued or running.
    const std::size_t before = [&] {
      std::lock_guard<std::mutex> lock(acked.mu);
      return acked.versions.size();
    }();
    for (int waited_ms = 0; waited_ms < 60000; waited_ms += 5) {
      {
        std::lock_guard<std::mutex> lock(acked.mu);
        if (acked.versions.size() > before) break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(kill_after_ms(rng)));
    const int status = server.Kill(SIGKILL);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    stop = true;
    for (std::thread& t : clients) t.join();
    CheckRegistry(registry, &acked, round);
    if (::testing::Test::HasFatalFailure()) return;
    std::lock_guard<std::mutex> lock(acked.mu);
    acknowledged_versions = static_cast<int>(acked.versions.size());
  }
  // The rounds did real work: versions and alias moves were acknowledged
  // before the kills.
  EXPECT_GE(acknowledged_versions, kRounds);
  EXPECT_GT(acked.alias_event_ids.size(), 0u);
  std::printf("kill -9 rounds: %d, acknowledged versions: %d, acknowledged alias moves: %zu\n",
              kRounds, acknowledged_versions, acked.alias_event_ids.size());
}

}  // namespace
}  // namespace gyrocomp::testing
