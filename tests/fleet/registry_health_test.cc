// Health that follows the registry: a real gyrocomp-server on a PostgreSQL
// registry reached through the fault proxy. While the proxy is down (an
// outage: every connection closed, new ones refused) the health service
// answers NOT_SERVING, overall and for gyrocomp.v1.Compensation and
// gyrocomp.v1.Registry; when the proxy is back, SERVING again, without a
// restart.

#include <memory>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "client/client.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testutil/pg_fault_proxy.h"
#include "tests/testutil/postgres_cluster.h"
#include "tests/testutil/server_process.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::testing {
namespace {

const char* const kHealthNames[] = {"", "gyrocomp.v1.Compensation", "gyrocomp.v1.Registry"};

// Polls the health of `service` until it is `want` (bounded: 30 s, far more
// than the 0.2 s probe period; no timing is asserted).
bool WaitForHealth(Client& client, const std::string& service, ServingStatus want) {
  for (int i = 0; i < 300; ++i) {
    absl::StatusOr<ServingStatus> status = client.CheckHealth(service);
    if (status.ok() && *status == want) return true;
    absl::SleepFor(absl::Milliseconds(100));
  }
  return false;
}

TEST(RegistryHealthTest, NotServingWhilePostgresIsDownAndServingWhenItIsBack) {
  PostgresCluster& cluster = PostgresCluster::Shared();
  GYRO_ASSERT_OK_AND_ASSIGN(const std::string direct, cluster.NewDatabase());
  PgFaultProxy proxy(cluster.port());
  ASSERT_NE(proxy.port(), 0);
  const std::string dbname = direct.substr(direct.rfind('/') + 1);
  ServerProcess::Options options;
  options.registry_path =
      absl::StrCat("postgresql://postgres@127.0.0.1:", proxy.port(), "/", dbname);
  options.extra_args = {"--health-check-interval-s", "0.2"};
  GYRO_ASSERT_OK_AND_ASSIGN(std::unique_ptr<ServerProcess> server, ServerProcess::Start(options));

  ClientOptions client_options;
  client_options.addresses = {server->address()};
  client_options.call_deadline = absl::Seconds(5);
  GYRO_ASSERT_OK_AND_ASSIGN(std::unique_ptr<Client> client, Client::Create(client_options));
  for (const char* name : kHealthNames) {
    EXPECT_TRUE(WaitForHealth(*client, name, ServingStatus::kServing)) << "service " << name;
  }

  proxy.SetDown(true);
  for (const char* name : kHealthNames) {
    EXPECT_TRUE(WaitForHealth(*client, name, ServingStatus::kNotServing))
        << "service \"" << name << "\" still SERVING with PostgreSQL unreachable";
  }
  // A registry call fails meanwhile (and would also have triggered a probe).
  EXPECT_FALSE(client->ListGyros().ok());

  proxy.SetDown(false);
  for (const char* name : kHealthNames) {
    EXPECT_TRUE(WaitForHealth(*client, name, ServingStatus::kServing))
        << "service \"" << name << "\" did not come back with PostgreSQL";
  }
  EXPECT_THAT(client->ListGyros(), IsOk());
}

}  // namespace
}  // namespace gyrocomp::testing
