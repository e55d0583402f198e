// Round robin over replicas, seen from the replicas' own metrics: three
// gyrocomp-server replicas on one PostgreSQL registry, on 127.0.0.1,
// 127.0.0.2 and 127.0.0.3 at one port, and a DNS name that resolves to all
// three (a DNS server in the test, FakeDnsServer, that gRPC's resolver asks
// through dns://127.0.0.1:PORT/NAME). Checks that the client library and
// the CLI's --round-robin spread calls over every replica for a DNS name
// and for several literal addresses, that without round robin a client
// sticks to one, and that the registry size metrics count the PostgreSQL
// registry on every replica.

#include <cstdint>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "client/client.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "httplib.h"
#include "tests/client/remote/cli_runner.h"
#include "tests/client/remote/test_data.h"
#include "tests/fleet/fleet_client.h"
#include "tests/testutil/fake_dns_server.h"
#include "tests/testutil/postgres_cluster.h"
#include "tests/testutil/server_process.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::testing {
namespace {

const char* const kHosts[] = {"127.0.0.1", "127.0.0.2", "127.0.0.3"};
constexpr int kReplicas = 3;
const std::string kListGyros =
    "grpc_server_handled_total{grpc_code=\"OK\",grpc_method=\"ListGyros\","
    "grpc_service=\"gyrocomp.v1.Registry\",grpc_type=\"unary\"}";

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The value of the sample line `series` (name and labels exactly as
// written); 0 when absent (a counter not yet incremented).
double Value(const std::string& text, const std::string& series) {
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind(series + " ", 0) == 0) return std::stod(line.substr(series.size() + 1));
  }
  return 0;
}

struct Replica {
  std::unique_ptr<ServerProcess> server;
  std::string host;
  int metrics_port = 0;

  std::string Scrape() const {
    httplib::Client client(host, metrics_port);
    client.set_read_timeout(10, 0);
    httplib::Result result = client.Get("/metrics");
    EXPECT_TRUE(result) << "no answer from the metrics endpoint of " << host;
    return result ? result->body : "";
  }
};

class FleetRoundRobinTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    absl::StatusOr<std::string> db = PostgresCluster::Shared().NewDatabase();
    ASSERT_THAT(db, IsOk());
    // One port for all three hosts, as behind one DNS name.
    port_ = UnusedLoopbackPort();
    for (int i = 0; i < kReplicas; ++i) {
      auto replica = std::make_unique<Replica>();
      replica->host = kHosts[i];
      const std::string port_file = dir_->File(absl::StrCat("metrics-port-", i));
      ServerProcess::Options options;
      options.host = kHosts[i];
      options.port = port_;
      options.registry_path = *db;
      options.extra_args = {"--metrics-listen", absl::StrCat(kHosts[i], ":0"),
                            "--metrics-port-file", port_file};
      absl::StatusOr<std::unique_ptr<ServerProcess>> server = ServerProcess::Start(options);
      ASSERT_THAT(server, IsOk());
      replica->server = *std::move(server);
      for (int k = 0; k < 100 && replica->metrics_port == 0; ++k) {
        replica->metrics_port = std::atoi(ReadFile(port_file).c_str());
        if (replica->metrics_port == 0) absl::SleepFor(absl::Milliseconds(20));
      }
      ASSERT_NE(replica->metrics_port, 0) << "no metrics port from replica " << i;
      replicas_->push_back(std::move(replica));
    }
    dns_ = new FakeDnsServer({kHosts[0], kHosts[1], kHosts[2]});
    ASSERT_NE(dns_->port(), 0);
  }
  static void TearDownTestSuite() {
    delete dns_;
    dns_ = nullptr;
    replicas_->clear();
  }

  // "dns://127.0.0.1:DNSPORT/fleet.test:PORT": the name, asked of the
  // test's DNS server.
  static std::string DnsTarget() {
    return absl::StrCat("dns://127.0.0.1:", dns_->port(), "/fleet.test:", port_);
  }
  static std::vector<std::string> LiteralAddresses() {
    std::vector<std::string> out;
    for (const char* host : kHosts) out.push_back(absl::StrCat(host, ":", port_));
    return out;
  }
  // ListGyros calls each replica has answered so far.
  static std::vector<double> ListGyrosCalls() {
    std::vector<double> out;
    for (const auto& r : *replicas_) out.push_back(Value(r->Scrape(), kListGyros));
    return out;
  }
  static std::vector<double> Minus(const std::vector<double>& a, const std::vector<double>& b) {
    std::vector<double> out;
    for (std::size_t i = 0; i < a.size(); ++i) out.push_back(a[i] - b[i]);
    return out;
  }
  static std::string Show(const std::vector<double>& calls) {
    return absl::StrCat(calls[0], " / ", calls[1], " / ", calls[2]);
  }
  // Makes `n` ListGyros calls on one client and returns how many each
  // replica answered.
  static std::vector<double> SpreadOf(Client& client, int n) {
    const std::vector<double> before = ListGyrosCalls();
    for (int i = 0; i < n; ++i) EXPECT_THAT(client.ListGyros(), IsOk());
    return Minus(ListGyrosCalls(), before);
  }

  static inline TempDir* dir_ = new TempDir();
  static inline std::vector<std::unique_ptr<Replica>>* replicas_ =
      new std::vector<std::unique_ptr<Replica>>();
  static inline FakeDnsServer* dns_ = nullptr;
  static inline int port_ = 0;
};

TEST_F(FleetRoundRobinTest, DnsNameWithSeveralAddressesIsBalancedOverAll) {
  auto client = FleetClient({DnsTarget()}, true);
  ASSERT_NE(client, nullptr);
  const std::vector<double> spread = SpreadOf(*client, 30);
  std::printf("DNS name, round robin: ListGyros per replica %s\n", Show(spread).c_str());
  EXPECT_GT(dns_->a_queries(), 0);
  EXPECT_EQ(spread[0] + spread[1] + spread[2], 30);
  for (int i = 0; i < kReplicas; ++i) EXPECT_GE(spread[i], 5) << kHosts[i];
}

TEST_F(FleetRoundRobinTest, SeveralLiteralAddressesAreBalancedOverAll) {
  auto client = FleetClient(LiteralAddresses(), true);
  ASSERT_NE(client, nullptr);
  const std::vector<double> spread = SpreadOf(*client, 30);
  std::printf("three addresses, round robin: ListGyros per replica %s\n", Show(spread).c_str());
  EXPECT_EQ(spread[0] + spread[1] + spread[2], 30);
  for (int i = 0; i < kReplicas; ++i) EXPECT_GE(spread[i], 5) << kHosts[i];
}

TEST_F(FleetRoundRobinTest, WithoutRoundRobinADnsNameSticksToOneReplica) {
  auto client = FleetClient({DnsTarget()}, false);
  ASSERT_NE(client, nullptr);
  const std::vector<double> spread = SpreadOf(*client, 12);
  std::printf("DNS name, no round robin: ListGyros per replica %s\n", Show(spread).c_str());
  int used = 0;
  for (double n : spread) used += n > 0 ? 1 : 0;
  EXPECT_EQ(used, 1);
  EXPECT_EQ(spread[0] + spread[1] + spread[2], 12);
}

// The CLI, one process per call. A new channel's first call goes to the
// replica that connects first, so spreading short-lived clients is up to
// the order of the addresses: a round-robin DNS server rotates them, and
// the client shuffles a literal list under --round-robin. Without
// --round-robin a literal list is tried in order: every run uses the first.
TEST_F(FleetRoundRobinTest, CliRoundRobinFlagSpreadsCallsOverReplicas) {
  constexpr int kRuns = 15;
  std::string literal;
  for (const std::string& a : LiteralAddresses()) {
    absl::StrAppend(&literal, literal.empty() ? "" : ",", a);
  }
  auto run = [&](const std::string& server, bool round_robin) {
    const std::vector<double> before = ListGyrosCalls();
    for (int i = 0; i < kRuns; ++i) {
      std::vector<std::string> args = {"gyros", "list", "--server", server, "--timeout", "20"};
      if (round_robin) args.push_back("--round-robin");
      const CliResult r = RunCli(args);
      EXPECT_EQ(r.exit_code, 0) << r.err;
    }
    const std::vector<double> calls = Minus(ListGyrosCalls(), before);
    EXPECT_EQ(calls[0] + calls[1] + calls[2], kRuns) << server;
    return calls;
  };
  auto replicas_used = [](const std::vector<double>& calls) {
    int used = 0;
    for (double n : calls) used += n > 0 ? 1 : 0;
    return used;
  };
  const std::vector<double> sticky = run(literal, false);
  const std::vector<double> shuffled = run(literal, true);
  const std::vector<double> dns = run(DnsTarget(), true);
  std::printf(
      "CLI, %d runs each, calls per replica: three addresses %s, with --round-robin %s; "
      "DNS name with --round-robin %s\n",
      kRuns, Show(sticky).c_str(), Show(shuffled).c_str(), Show(dns).c_str());
  EXPECT_EQ(sticky[0], kRuns);  // the first address, every time
  EXPECT_GE(replicas_used(shuffled), 2);
  EXPECT_GE(replicas_used(dns), 2);
  // The flag's environment variable does the same.
  const std::vector<double> before = ListGyrosCalls();
  const CliResult r =
      RunCli({"gyros", "list"}, {{"GYROCOMP_SERVER", DnsTarget()}, {"GYROCOMP_ROUND_ROBIN", "1"}});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::vector<double> one = Minus(ListGyrosCalls(), before);
  EXPECT_EQ(one[0] + one[1] + one[2], 1);
}

// gyrocomp_registry_gyros, _versions and _size_bytes count the shared
// PostgreSQL registry, the same on every replica.
TEST_F(FleetRoundRobinTest, RegistrySizeMetricsCountThePostgresRegistry) {
  auto client = FleetClient({LiteralAddresses()[0]}, false);
  ASSERT_NE(client, nullptr);
  const std::vector<Record> records = StartupRecords("RR-SIZE", 3);
  TrainSpec spec;
  spec.serial = "RR-SIZE";
  spec.recipe = "linear";
  spec.station_id = "fleet-metrics";
  for (int i = 0; i < 2; ++i) ASSERT_THAT(client->Train(spec, records), IsOk());
  double bytes = -1;
  for (const auto& replica : *replicas_) {
    const std::string text = replica->Scrape();
    SCOPED_TRACE(replica->host);
    EXPECT_EQ(Value(text, "gyrocomp_registry_gyros"), 1);
    EXPECT_EQ(Value(text, "gyrocomp_registry_versions"), 2);
    const double db = Value(text, "gyrocomp_registry_size_bytes{file=\"db\"}");
    EXPECT_GT(db, 0);
    if (bytes < 0) bytes = db;
    EXPECT_EQ(db, bytes);  // one registry
    EXPECT_EQ(text.find("gyrocomp_registry_size_bytes{file=\"wal\"}"), std::string::npos);
  }
}

}  // namespace
}  // namespace gyrocomp::testing
