// Client::CheckHealth and `gyrocomp health` against a real gyrocomp-server:
// the standard grpc.health.v1 service the container image's HEALTHCHECK
// uses.

#include <string>

#include "client/client.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/client/remote/cli_runner.h"
#include "tests/testutil/server_process.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::CliResult;
using ::gyrocomp::testing::RunCli;
using ::gyrocomp::testing::ServerProcess;
using ::gyrocomp::testing::StatusIs;
using ::testing::HasSubstr;

constexpr char kTokens[] = "0123456789abcdef0123456789abcdef station bench-1\n";

class HealthTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ServerProcess::Options options;
    options.tokens_text = kTokens;
    GYRO_ASSERT_OK_AND_ASSIGN(server_, ServerProcess::Start(options));
  }

  std::unique_ptr<Client> Connect(const std::string& address) {
    ClientOptions options;
    options.addresses = {address};
    options.call_deadline = absl::Seconds(2);
    options.connect_timeout = absl::Seconds(2);
    absl::StatusOr<std::unique_ptr<Client>> client = Client::Create(std::move(options));
    EXPECT_TRUE(client.ok()) << client.status();
    return client.ok() ? *std::move(client) : nullptr;
  }

  std::unique_ptr<ServerProcess> server_;
};

TEST_F(HealthTest, ServerAndItsServicesAreServingWithoutAToken) {
  std::unique_ptr<Client> client = Connect(server_->address());
  ASSERT_NE(client, nullptr);
  absl::StatusOr<ServingStatus> whole = client->CheckHealth();
  ASSERT_TRUE(whole.ok()) << whole.status();
  EXPECT_EQ(*whole, ServingStatus::kServing);
  for (const char* service : {"gyrocomp.v1.Compensation", "gyrocomp.v1.Registry"}) {
    absl::StatusOr<ServingStatus> s = client->CheckHealth(service);
    ASSERT_TRUE(s.ok()) << service << ": " << s.status();
    EXPECT_EQ(*s, ServingStatus::kServing) << service;
  }
}

TEST_F(HealthTest, UnknownServiceIsNotFound) {
  std::unique_ptr<Client> client = Connect(server_->address());
  ASSERT_NE(client, nullptr);
  EXPECT_THAT(client->CheckHealth("gyrocomp.v1.NoSuchService").status(),
              StatusIs(absl::StatusCode::kNotFound));
}

TEST_F(HealthTest, NoServerIsUnavailable) {
  std::unique_ptr<Client> client =
      Connect("127.0.0.1:" + std::to_string(testing::UnusedLoopbackPort()));
  ASSERT_NE(client, nullptr);
  const absl::StatusCode code = client->CheckHealth().status().code();
  EXPECT_TRUE(code == absl::StatusCode::kUnavailable || code == absl::StatusCode::kDeadlineExceeded)
      << code;
}

TEST_F(HealthTest, CliPrintsServingAndExitsZero) {
  CliResult r = RunCli({"health", "--server", server_->address()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "SERVING\n");

  CliResult j = RunCli(
      {"health", "--server", server_->address(), "--json", "--service", "gyrocomp.v1.Registry"});
  EXPECT_EQ(j.exit_code, 0) << j.err;
  nlohmann::json parsed = nlohmann::json::parse(j.out, nullptr, false);
  ASSERT_FALSE(parsed.is_discarded()) << j.out;
  EXPECT_EQ(parsed["status"], "SERVING");
  EXPECT_EQ(parsed["service"], "gyrocomp.v1.Registry");
}

TEST_F(HealthTest, CliExitCodesForUnknownServiceAndNoServer) {
  CliResult unknown =
      RunCli({"health", "--server", server_->address(), "--service", "gyrocomp.v1.NoSuchService"});
  EXPECT_EQ(unknown.exit_code, 3) << unknown.err;

  const std::string nobody = "127.0.0.1:" + std::to_string(testing::UnusedLoopbackPort());
  CliResult down = RunCli({"health", "--server", nobody, "--timeout", "1"});
  EXPECT_EQ(down.exit_code, 5) << down.err;
  EXPECT_THAT(down.err, HasSubstr("gyrocomp: error:"));
}

}  // namespace
}  // namespace gyrocomp
