// gyrocomp-compensate-driver: drives Compensate streams at full speed
// against gyrocomp-server or gyrocomp-echo and prints throughput, CPU and
// round-trip percentiles. bench/rpc/run_floor.sh runs it against both.
//
//   build/bench/rpc/gyrocomp-compensate-driver --target 127.0.0.1:50051
//     --streams 4 --batch 1000 --seconds 5 --server-pid 1234
//
// Each stream has its own channel (its own TCP connection). After
// --warmup-s the counters are zeroed and the next --seconds are measured.
// Output: one line of key=value pairs (see Print below).

#include <grpcpp/grpcpp.h>
#include <sys/types.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "CLI/CLI.hpp"
#include "bench/rpc/cpu_time.h"
#include "bench/rpc/stream_load.h"

namespace gyrocomp::bench {
namespace {

struct DriverOptions {
  std::string target = "127.0.0.1:50051";
  int streams = 4;
  double seconds = 5.0;
  double warmup_s = 1.0;
  int server_pid = 0;  // 0: server CPU not measured
  std::string label;
  StreamLoadOptions stream;
};

double Percentile(std::vector<double>& v, double q) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

std::int64_t TotalSamples(const std::vector<std::unique_ptr<StreamLoad>>& loads) {
  std::int64_t total = 0;
  for (const auto& l : loads) total += l->samples_answered();
  return total;
}

int Run(const DriverOptions& o) {
  std::vector<std::unique_ptr<StreamLoad>> loads;
  for (int s = 0; s < o.streams; ++s) {
    grpc::ChannelArguments args;
    args.SetMaxReceiveMessageSize(64 * 1024 * 1024);
    args.SetMaxSendMessageSize(64 * 1024 * 1024);
    args.SetInt("gyrocomp.bench.stream", s);  // distinct args: own connection
    auto channel = grpc::CreateCustomChannel(o.target, grpc::InsecureChannelCredentials(), args);
    absl::StatusOr<std::unique_ptr<StreamLoad>> load = StreamLoad::Start(channel, o.stream);
    if (!load.ok()) {
      std::fprintf(stderr, "stream %d: %s\n", s, load.status().ToString().c_str());
      return 1;
    }
    loads.push_back(*std::move(load));
  }
  using Clock = std::chrono::steady_clock;
  std::this_thread::sleep_for(std::chrono::duration<double>(o.warmup_s));
  for (auto& l : loads) l->set_recording(true);
  const std::int64_t samples0 = TotalSamples(loads);
  const double client_cpu0 = SelfCpuSeconds();
  const double server_cpu0 = o.server_pid > 0 ? ProcessCpuSeconds(o.server_pid) : 0.0;
  const Clock::time_point t0 = Clock::now();
  std::this_thread::sleep_for(std::chrono::duration<double>(o.seconds));
  const std::int64_t samples1 = TotalSamples(loads);
  const double client_cpu1 = SelfCpuSeconds();
  const double server_cpu1 = o.server_pid > 0 ? ProcessCpuSeconds(o.server_pid) : 0.0;
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  for (auto& l : loads) l->set_recording(false);

  std::vector<double> round_trips;
  int failures = 0;
  for (auto& l : loads) {
    if (absl::Status s = l->Stop(); !s.ok()) {
      std::fprintf(stderr, "stream ended with %s\n", s.ToString().c_str());
      ++failures;
    }
    round_trips.insert(round_trips.end(), l->round_trips_s().begin(), l->round_trips_s().end());
  }
  const double samples = static_cast<double>(samples1 - samples0);
  const double server_cpu = server_cpu1 - server_cpu0;
  std::printf(
      "label=%s streams=%d batch=%d window=%d wall_s=%.2f samples_per_s=%.0f "
      "batches=%zu server_cpu_s=%.2f server_cpu_ns_per_sample=%.1f "
      "client_cpu_s=%.2f "
      "rtt_p50_us=%.1f rtt_p90_us=%.1f rtt_p99_us=%.1f\n",
      o.label.c_str(), o.streams, o.stream.batch_samples, o.stream.window, wall, samples / wall,
      round_trips.size(), o.server_pid > 0 ? server_cpu : -1.0,
      o.server_pid > 0 && samples > 0 ? 1e9 * server_cpu / samples : -1.0,
      client_cpu1 - client_cpu0, 1e6 * Percentile(round_trips, 0.5),
      1e6 * Percentile(round_trips, 0.9), 1e6 * Percentile(round_trips, 0.99));
  return failures == 0 ? 0 : 1;
}

}  // namespace
}  // namespace gyrocomp::bench

int main(int argc, char** argv) {
  gyrocomp::bench::DriverOptions o;
  CLI::App app{"gyrocomp-compensate-driver: Compensate throughput and round trips"};
  app.add_option("--target", o.target, "host:port of gyrocomp-server or gyrocomp-echo");
  app.add_option("--serial", o.stream.serial, "gyro to compensate (its production model)");
  app.add_option("--streams", o.streams, "concurrent streams")->check(CLI::PositiveNumber);
  app.add_option("--batch", o.stream.batch_samples, "samples per batch")
      ->check(CLI::PositiveNumber);
  app.add_option("--window", o.stream.window, "batches in flight per stream (1: lock step)")
      ->check(CLI::PositiveNumber);
  app.add_option("--seconds", o.seconds, "measured seconds")->check(CLI::PositiveNumber);
  app.add_option("--warmup-s", o.warmup_s, "seconds before measuring");
  app.add_option("--server-pid", o.server_pid, "server process whose CPU time to report");
  app.add_option("--label", o.label, "free text echoed in the output line");
  CLI11_PARSE(app, argc, argv);
  return gyrocomp::bench::Run(o);
}
