// Retries on UNAVAILABLE, several addresses, and what calls that are never
// repeated do when no server answers.

#include <atomic>
#include <thread>

#include "client/client.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/client/remote/test_data.h"
#include "tests/testutil/server_process.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::IsOk;
using ::gyrocomp::testing::ServerProcess;
using ::gyrocomp::testing::StatusIs;
using ::gyrocomp::testing::UnusedLoopbackPort;
using ::testing::HasSubstr;

std::string Loopback(int port) { return "127.0.0.1:" + std::to_string(port); }

ClientOptions FastRetries(std::vector<std::string> addresses, std::atomic<int>* retries) {
  ClientOptions options;
  options.addresses = std::move(addresses);
  options.retry.max_attempts = 40;
  options.retry.initial_backoff = absl::Milliseconds(50);
  options.retry.max_backoff = absl::Milliseconds(400);
  options.retry.on_retry = [retries](int, const absl::Status& status, absl::Duration) {
    EXPECT_EQ(status.code(), absl::StatusCode::kUnavailable);
    ++*retries;
  };
  options.call_deadline = absl::Seconds(60);
  return options;
}

TEST(RemoteRetryTest, ReadsWaitForAServerThatStartsLate) {
  const int port = UnusedLoopbackPort();
  std::atomic<int> retries{0};
  ClientOptions options = FastRetries({Loopback(port)}, &retries);
  options.retry.max_attempts =
      1000;  // bounded by the 60 s deadline: a loaded machine starts slowly
  GYRO_ASSERT_OK_AND_ASSIGN(auto client, Client::Create(options));
  std::unique_ptr<ServerProcess> server;
  std::thread starter([&] {
    absl::SleepFor(absl::Milliseconds(800));
    ServerProcess::Options options;
    options.port = port;
    auto started = ServerProcess::Start(options);
    ASSERT_TRUE(started.ok()) << started.status();
    server = *std::move(started);
  });
  absl::StatusOr<GyroPage> page = client->ListGyros();
  starter.join();
  ASSERT_THAT(page, IsOk());
  EXPECT_TRUE(page->gyros.empty());
  EXPECT_GE(retries.load(), 1);
}

TEST(RemoteRetryTest, GivesUpAfterMaxAttemptsWithUnavailable) {
  std::atomic<int> retries{0};
  ClientOptions options = FastRetries({Loopback(UnusedLoopbackPort())}, &retries);
  options.retry.max_attempts = 3;
  GYRO_ASSERT_OK_AND_ASSIGN(auto client, Client::Create(options));
  EXPECT_THAT(client->GetModel("GYRO-1"),
              StatusIs(absl::StatusCode::kUnavailable, HasSubstr("3 attempts")));
  EXPECT_EQ(retries.load(), 2);
  // Evaluate is a read too.
  retries = 0;
  EXPECT_THAT(
      client->Evaluate("GYRO-1", ModelSelector::Latest(), testing::StartupRecords("GYRO-1", 1)),
      StatusIs(absl::StatusCode::kUnavailable));
  EXPECT_EQ(retries.load(), 2);
}

TEST(RemoteRetryTest, WritesAreNotRepeatedAndFailAfterTheConnectTimeout) {
  std::atomic<int> retries{0};
  ClientOptions options = FastRetries({Loopback(UnusedLoopbackPort())}, &retries);
  options.connect_timeout = absl::Milliseconds(300);
  GYRO_ASSERT_OK_AND_ASSIGN(auto client, Client::Create(options));
  EXPECT_THAT(client->SetAlias("GYRO-1", "production", 1),
              StatusIs(absl::StatusCode::kUnavailable, HasSubstr("cannot reach")));
  EXPECT_THAT(client->DeleteModel("GYRO-1", 1), StatusIs(absl::StatusCode::kUnavailable));
  TrainSpec spec;
  spec.serial = "GYRO-1";
  EXPECT_THAT(client->Train(spec, testing::StartupRecords("GYRO-1", 1)),
              StatusIs(absl::StatusCode::kUnavailable));
  EXPECT_EQ(retries.load(), 0);
}

TEST(RemoteRetryTest, MovesOnToTheNextAddressAndStaysThere) {
  GYRO_ASSERT_OK_AND_ASSIGN(auto server, ServerProcess::Start());
  std::atomic<int> retries{0};
  GYRO_ASSERT_OK_AND_ASSIGN(
      auto client,
      Client::Create(FastRetries({Loopback(UnusedLoopbackPort()), server->address()}, &retries)));
  ASSERT_THAT(client->ListGyros(), IsOk());
  EXPECT_EQ(retries.load(), 1);
  ASSERT_THAT(client->ListGyros(), IsOk());
  EXPECT_EQ(retries.load(), 1);
  // Calls that are not retried find the reachable address too.
  EXPECT_THAT(client->SetAlias("NO-SUCH", "production", 1), StatusIs(absl::StatusCode::kNotFound));
}

TEST(RemoteRetryTest, StreamBreaksWhenTheServerDiesAndReopensAfterItRestarts) {
  const int port = UnusedLoopbackPort();
  ServerProcess::Options first;
  first.port = port;
  GYRO_ASSERT_OK_AND_ASSIGN(auto server, ServerProcess::Start(first));
  const std::string registry = server->registry_path();
  std::atomic<int> retries{0};
  GYRO_ASSERT_OK_AND_ASSIGN(auto client, Client::Create(FastRetries({Loopback(port)}, &retries)));
  TrainSpec spec;
  spec.serial = "GYRO-S1";
  spec.recipe = "linear";
  const std::vector<Record> records = testing::StartupRecords("GYRO-S1", 1);
  ASSERT_THAT(client->Train(spec, records), IsOk());
  GYRO_ASSERT_OK_AND_ASSIGN(auto stream,
                            client->OpenCompensateStream("GYRO-S1", ModelSelector::Latest()));
  const std::vector<SampleBatch> batches = SplitRecord(records[0], 0, 100);
  ASSERT_THAT(stream->Process(batches[0]), IsOk());

  // The stopped server's directory (and registry) lives on with `server`.
  server->Stop(/*hard=*/true);
  EXPECT_THAT(stream->Process(batches[1]), StatusIs(absl::StatusCode::kUnavailable));

  ServerProcess::Options again;
  again.port = port;
  again.registry_path = registry;
  GYRO_ASSERT_OK_AND_ASSIGN(auto restarted, ServerProcess::Start(again));
  GYRO_ASSERT_OK_AND_ASSIGN(auto reopened,
                            client->OpenCompensateStream("GYRO-S1", ModelSelector::Latest()));
  EXPECT_EQ(reopened->info().version, 1);
  EXPECT_THAT(reopened->Process(batches[0]), IsOk());
  EXPECT_THAT(reopened->Finish(), IsOk());
}

}  // namespace
}  // namespace gyrocomp
