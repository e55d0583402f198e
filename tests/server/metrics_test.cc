// The Prometheus endpoint: the histogram and scrape-time family primitives,
// then a real server with --metrics-listen scraped over HTTP after real
// calls (gRPC metrics under go-grpc-prometheus' names and labels, the domain
// metrics, build info, process_*), its output checked by Debian's
// `promtool check metrics`.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <map>
#include <regex>
#include <thread>

#include "server/metrics/histogram.h"
#include "server/metrics/metric_families.h"
#include "server/metrics/process_metrics.h"
#include "tests/server/test_server.h"
#include "version/version.h"

// Last: it pulls in <resolv.h>, whose _res macro breaks Eigen's headers.
#include <httplib.h>

namespace gyrocomp::testing {
namespace {

using ::testing::HasSubstr;

TEST(HistogramTest, CountsAreCumulativeAndLeIsInclusive) {
  Histogram h({1.0, 2.0, 5.0});
  for (double v : {0.5, 1.0, 1.5, 2.0, 7.0}) h.Observe(v);
  const Histogram::Snapshot s = h.snapshot();
  EXPECT_THAT(s.cumulative, ::testing::ElementsAre(2u, 4u, 4u, 5u));
  EXPECT_EQ(s.count, 5u);
  EXPECT_DOUBLE_EQ(s.sum, 12.0);
}

TEST(HistogramTest, ConcurrentObservationsAreAllCounted) {
  Histogram h(Histogram::LatencyBoundsS());
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&h] {
      for (int i = 0; i < 10000; ++i) h.Observe(0.001);
    });
  }
  for (std::thread& t : threads) t.join();
  const Histogram::Snapshot s = h.snapshot();
  EXPECT_EQ(s.count, 40000u);
  EXPECT_NEAR(s.sum, 40.0, 1e-9);
}

TEST(MetricFamiliesTest, SerializesCountersGaugesHistogramsAndEscapes) {
  MetricFamilies out;
  out.Counter("x_total", "Help.").Sample({{"serial", "a\"b\\c\nd"}}, 3);
  out.Gauge("y", "A gauge.").Sample({}, 0.25);
  Histogram h({0.5});
  h.Observe(0.1);
  out.Histogram("z_seconds", "A histogram.").Series({{"method", "M"}}, h.snapshot());
  std::vector<prometheus::MetricFamily> families;
  out.AppendTo(&families);
  const std::string text = SerializeText(families);
  EXPECT_THAT(text, HasSubstr("# TYPE x_total counter\nx_total{serial=\"a\\\"b\\\\c\\nd\"} 3\n"));
  EXPECT_THAT(text, HasSubstr("# TYPE y gauge\ny 0.25\n"));
  EXPECT_THAT(text, HasSubstr("z_seconds_bucket{method=\"M\",le=\"0.5\"} 1\n"));
  EXPECT_THAT(text, HasSubstr("z_seconds_bucket{method=\"M\",le=\"+Inf\"} 1\n"));
  EXPECT_THAT(text, HasSubstr("z_seconds_count{method=\"M\"} 1\n"));
}

TEST(ProcessMetricsTest, ReadsThisProcess) {
  MetricFamilies out;
  AppendProcessMetrics(out);
  std::vector<prometheus::MetricFamily> families;
  out.AppendTo(&families);
  std::map<std::string, double> value;
  for (const prometheus::MetricFamily& f : families) {
    ASSERT_EQ(f.metric.size(), 1u) << f.name << " has no sample";
    value[f.name] = f.type == prometheus::MetricType::Counter ? f.metric[0].counter.value
                                                              : f.metric[0].gauge.value;
  }
  EXPECT_GT(value["process_resident_memory_bytes"], 1e6);
  EXPECT_GE(value["process_virtual_memory_bytes"], value["process_resident_memory_bytes"]);
  EXPECT_GE(value["process_open_fds"], 3);  // stdin, stdout, stderr
  EXPECT_GT(value["process_max_fds"], value["process_open_fds"]);
  EXPECT_GE(value["process_cpu_seconds_total"], 0);
  EXPECT_GE(value["process_threads"], 1);
  // Started after 2020 and not in the future.
  EXPECT_GT(value["process_start_time_seconds"], 1.5e9);
  EXPECT_LE(value["process_start_time_seconds"], static_cast<double>(std::time(nullptr)) + 1);
}

// GET /metrics from the server's endpoint.
std::string Scrape(int port) {
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(10, 0);
  httplib::Result result = client.Get("/metrics");
  if (!result) return "";
  EXPECT_EQ(result->status, 200);
  EXPECT_THAT(result->get_header_value("Content-Type"), HasSubstr("version=0.0.4"));
  return result->body;
}

// The value of the sample line `series` (name and labels exactly as
// written), or -1 when absent.
double Value(const std::string& text, const std::string& series) {
  const std::string prefix = series + " ";
  std::size_t at = 0;
  while ((at = text.find(prefix, at)) != std::string::npos) {
    if (at == 0 || text[at - 1] == '\n') {
      return std::strtod(text.c_str() + at + prefix.size(), nullptr);
    }
    at += prefix.size();
  }
  return -1;
}

class MetricsEndpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ServerOptions options = TestOptions(dir_);
    options.metrics_listen = "127.0.0.1:0";
    server_ = std::make_unique<TestServer>(options);
    ASSERT_TRUE(server_->ok()) << server_->start_status();
    ASSERT_GT(server_->server().metrics_port(), 0);
    compensation_ = v1::Compensation::NewStub(server_->Channel());
  }

  TempDir dir_;
  std::unique_ptr<TestServer> server_;
  std::unique_ptr<v1::Compensation::Stub> compensation_;
};

TEST_F(MetricsEndpointTest, CountsCallsSamplesStreamsAndTrainings) {
  const std::vector<v1::SampleBatch> batches = RecordsToBatches(SimRecords("GYRO-M", 2, 5), 200);
  TrainCall train = Train(*compensation_, LinearSpec("GYRO-M"), batches);
  ASSERT_TRUE(train.status.ok()) << train.status.error_message();
  std::int64_t samples = 0;
  for (const v1::SampleBatch& b : batches) samples += b.t_s_size();
  for (int i = 0; i < 2; ++i) {
    CompensateCall call =
        Compensate(*compensation_, CompensateRequests(Header("GYRO-M", 1), batches));
    ASSERT_TRUE(call.status.ok()) << call.status.error_message();
  }
  // An unknown serial: one NOT_FOUND.
  EXPECT_EQ(Compensate(*compensation_, CompensateRequests(Header("GYRO-NONE", 1), batches))
                .status.error_code(),
            grpc::StatusCode::NOT_FOUND);

  // The server side of a finished stream goes away shortly after the
  // client has its status (a Train reactor at its next poll, the metrics
  // interceptor's hook after the status is sent); wait (bounded) for it.
  const std::string compensate =
      "grpc_method=\"Compensate\",grpc_service=\"gyrocomp.v1.Compensation\","
      "grpc_type=\"bidi_stream\"";
  std::string text;
  for (int i = 0; i < 100; ++i) {
    text = Scrape(server_->server().metrics_port());
    if (Value(text, "gyrocomp_open_streams{kind=\"Compensate\"}") == 0 &&
        Value(text, "gyrocomp_open_streams{kind=\"Train\"}") == 0 &&
        Value(text, "gyrocomp_rpc_in_flight{" + compensate + "}") == 0 &&
        Value(text, "grpc_server_handling_seconds_count{" + compensate + "}") == 3 &&
        Value(text, "gyrocomp_trainings_total{code=\"OK\"}") == 1) {
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_EQ(Value(text, "grpc_server_started_total{" + compensate + "}"), 3);
  EXPECT_EQ(Value(text, "grpc_server_handled_total{grpc_code=\"OK\"," + compensate + "}"), 2);
  EXPECT_EQ(Value(text, "grpc_server_handled_total{grpc_code=\"NotFound\"," + compensate + "}"), 1);
  EXPECT_EQ(Value(text, "gyrocomp_rpc_errors_total{" + compensate + "}"), 1);
  EXPECT_EQ(Value(text, "grpc_server_handling_seconds_count{" + compensate + "}"), 3);
  EXPECT_EQ(Value(text,
                  "grpc_server_started_total{grpc_method=\"Train\","
                  "grpc_service=\"gyrocomp.v1.Compensation\",grpc_type=\"bidi_stream\"}"),
            1);
  EXPECT_EQ(Value(text, "gyrocomp_rpc_in_flight{" + compensate + "}"), 0);
  EXPECT_EQ(Value(text, "gyrocomp_samples_compensated_total"), static_cast<double>(2 * samples));
  EXPECT_EQ(Value(text, "gyrocomp_open_streams{kind=\"Compensate\"}"), 0);
  EXPECT_EQ(Value(text, "gyrocomp_open_streams{kind=\"Train\"}"), 0);
  EXPECT_EQ(Value(text, "gyrocomp_trainings_total{code=\"OK\"}"), 1);
  EXPECT_EQ(Value(text, "gyrocomp_training_duration_seconds_count"), 1);
  EXPECT_EQ(Value(text, "gyrocomp_training_queue_depth"), 0);
  // The first Compensate decoded the model (training does not fill the
  // cache); the second found it.
  EXPECT_EQ(Value(text, "gyrocomp_model_cache_misses_total"), 1);
  EXPECT_GE(Value(text, "gyrocomp_model_cache_hits_total"), 1);
  EXPECT_GT(Value(text, "gyrocomp_registry_size_bytes{file=\"db\"}"), 0);
  EXPECT_EQ(Value(text, "gyrocomp_registry_gyros"), 1);
  EXPECT_EQ(Value(text, "gyrocomp_registry_versions"), 1);
  EXPECT_GT(Value(text, "process_resident_memory_bytes"), 0);
  EXPECT_GT(Value(text, "process_start_time_seconds"), 0);
  EXPECT_GT(Value(text, "process_open_fds"), 0);
  EXPECT_EQ(Value(text, "gyrocomp_registry_up"), 1);
  EXPECT_EQ(Value(text, "gyrocomp_training_queue_capacity"), 16);
  EXPECT_EQ(Value(text, std::string("gyrocomp_build_info{build_type=\"") + BuildType() +
                            "\",revision=\"" + GitRevision() + "\",version=\"" + ProjectVersion() +
                            "\"}"),
            1);
}

TEST_F(MetricsEndpointTest, OutputPassesPromtool) {
  const std::vector<v1::SampleBatch> batches = RecordsToBatches(SimRecords("GYRO-P", 2, 6), 300);
  ASSERT_TRUE(Train(*compensation_, LinearSpec("GYRO-P"), batches).status.ok());
  ASSERT_TRUE(
      Compensate(*compensation_, CompensateRequests(Header("GYRO-P", 1), batches)).status.ok());
  const std::string path = dir_.File("metrics.txt");
  std::ofstream(path) << Scrape(server_->server().metrics_port());
  const std::string command = "promtool check metrics < " + path + " > " + path + ".log 2>&1";
  const int rc = std::system(command.c_str());
  std::ifstream log(path + ".log");
  const std::string output((std::istreambuf_iterator<char>(log)), {});
  EXPECT_EQ(rc, 0) << "promtool (Debian package prometheus, installed by "
                      "scripts/setup) said:\n"
                   << output;
}

TEST_F(MetricsEndpointTest, OtherPathsAreNotFound) {
  httplib::Client client("127.0.0.1", server_->server().metrics_port());
  httplib::Result result = client.Get("/");
  ASSERT_TRUE(result);
  EXPECT_EQ(result->status, 404);
}

TEST(MetricsOptionsTest, UnusableMetricsAddressFailsStart) {
  TempDir dir;
  ServerOptions options = TestOptions(dir);
  options.metrics_listen = "no-port-here";
  TestServer server(options);
  EXPECT_FALSE(server.ok());
  EXPECT_EQ(server.start_status().code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace gyrocomp::testing
