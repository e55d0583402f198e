// gyrocomp-registry-fleet: registry RPC latencies and server memory against
// a gyrocomp-server whose registry gyrocomp-seed-registry filled with
// --gyros x --versions (serials BENCH-00000 ...). run_fleet.sh starts the
// server and runs this.
//
//   build/bench/fleet/gyrocomp-registry-fleet --target 127.0.0.1:50051
//     --gyros 10000 --versions 10 --server-pid 1234
//
// Phases, one client thread, each call timed from send to answer:
//   ListModels     random gyros, first page (all 10 versions);
//   GetModel cold  random (gyro, version) pairs, each asked for the first
//                  time since the server started (include_model: bytes too);
//   GetModel warm  the same pairs again;
//   SetAlias       "candidate" moved to a random version of a random gyro;
//   Compensate open, cold: the first stream on a gyro (model cache miss:
//                  registry read + decode); warm: a second stream on it;
//   memory         server RSS before and after --cached-models distinct
//                  models were loaded (cold opens above), and before and after
//                  --open-streams streams were opened and held.
// Output: one "name p50_us= p99_us= n=" line per phase and the memory lines.

#include <grpcpp/grpcpp.h>
#include <sys/types.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "CLI/CLI.hpp"
#include "absl/strings/str_format.h"
#include "bench/rpc/cpu_time.h"
#include "gyrocomp/v1/compensation.grpc.pb.h"
#include "gyrocomp/v1/registry.grpc.pb.h"

namespace gyrocomp::bench {
namespace {

using Clock = std::chrono::steady_clock;

struct FleetOptions {
  std::string target = "127.0.0.1:50051";
  int gyros = 10000;
  int versions = 10;
  int calls = 2000;          // per latency phase
  int cached_models = 1000;  // distinct models loaded for the memory figure
  int open_streams = 1000;
  int server_pid = 0;
};

std::string Serial(int g) { return absl::StrFormat("BENCH-%05d", g); }

class Latencies {
 public:
  template <typename F>
  bool Time(F&& call) {
    const Clock::time_point t0 = Clock::now();
    const bool ok = call();
    samples_.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    if (!ok) ++failures_;
    return ok;
  }
  void Print(const char* name) {
    std::sort(samples_.begin(), samples_.end());
    const auto at = [&](double q) {
      return samples_.empty()
                 ? 0.0
                 : samples_[static_cast<std::size_t>(q * static_cast<double>(samples_.size() - 1))];
    };
    std::printf("%-22s p50_us=%.0f p90_us=%.0f p99_us=%.0f n=%zu failures=%d\n", name, at(0.5),
                at(0.9), at(0.99), samples_.size(), failures_);
  }

 private:
  std::vector<double> samples_;
  int failures_ = 0;
};

// An open Compensate stream (header sent, StreamOpened read).
struct OpenStream {
  std::unique_ptr<grpc::ClientContext> context;
  std::unique_ptr<grpc::ClientReaderWriter<v1::CompensateRequest, v1::CompensateResponse>> rw;
};

bool Open(v1::Compensation::Stub& stub, const std::string& serial, OpenStream* s) {
  s->context = std::make_unique<grpc::ClientContext>();
  s->rw = stub.Compensate(s->context.get());
  v1::CompensateRequest header;
  header.mutable_header()->set_serial(serial);
  v1::CompensateResponse opened;
  return s->rw->Write(header) && s->rw->Read(&opened) && opened.has_opened();
}

void Close(OpenStream* s) {
  s->rw->WritesDone();
  s->rw->Finish();
}

void PrintRss(const char* what, long before_kib, long after_kib, int n) {
  std::printf("%-22s rss_before_mib=%.1f rss_after_mib=%.1f per_item_kib=%.1f n=%d\n", what,
              before_kib / 1024.0, after_kib / 1024.0,
              n > 0 ? static_cast<double>(after_kib - before_kib) / n : 0.0, n);
}

int Run(const FleetOptions& o) {
  auto channel = grpc::CreateChannel(o.target, grpc::InsecureChannelCredentials());
  auto registry = v1::Registry::NewStub(channel);
  auto compensation = v1::Compensation::NewStub(channel);
  std::mt19937_64 random(7);
  std::uniform_int_distribution<int> gyro(0, o.gyros - 1);
  std::uniform_int_distribution<int> version(1, o.versions);

  Latencies list;
  for (int k = 0; k < o.calls; ++k) {
    v1::ListModelsRequest request;
    request.set_serial(Serial(gyro(random)));
    list.Time([&] {
      grpc::ClientContext context;
      v1::ListModelsResponse response;
      return registry->ListModels(&context, request, &response).ok() &&
             response.models_size() == std::min(o.versions, 100);
    });
  }
  list.Print("ListModels");

  // Distinct pairs, so the cold pass never repeats one.
  std::vector<std::pair<int, int>> pairs;
  for (int k = 0; k < o.calls; ++k) pairs.emplace_back(gyro(random), version(random));
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  std::shuffle(pairs.begin(), pairs.end(), random);
  for (const char* pass : {"GetModel cold", "GetModel warm"}) {
    Latencies get;
    for (const auto& [g, v] : pairs) {
      v1::GetModelRequest request;
      request.set_serial(Serial(g));
      request.mutable_selector()->set_version(v);
      request.set_include_model(true);
      get.Time([&] {
        grpc::ClientContext context;
        v1::GetModelResponse response;
        return registry->GetModel(&context, request, &response).ok() && !response.model().empty();
      });
    }
    get.Print(pass);
  }

  Latencies alias;
  for (int k = 0; k < o.calls; ++k) {
    v1::SetAliasRequest request;
    request.set_serial(Serial(gyro(random)));
    request.set_alias("candidate");
    request.set_version(version(random));
    alias.Time([&] {
      grpc::ClientContext context;
      v1::SetAliasResponse response;
      return registry->SetAlias(&context, request, &response).ok();
    });
  }
  alias.Print("SetAlias");

  // Compensate opens on distinct gyros: cold, then warm; the cold pass also
  // fills the model cache for the memory figure.
  const int cached = std::min(o.cached_models, o.gyros);
  const long rss0 = o.server_pid > 0 ? ProcessRssKib(o.server_pid) : 0;
  for (const char* pass : {"Compensate open cold", "Compensate open warm"}) {
    Latencies open;
    for (int g = 0; g < cached; ++g) {
      OpenStream s;
      open.Time([&] { return Open(*compensation, Serial(g), &s); });
      Close(&s);
    }
    open.Print(pass);
  }
  if (o.server_pid > 0) {
    PrintRss("cached models", rss0, ProcessRssKib(o.server_pid), cached);
  }

  // Streams held open, spread over 10 channels (gRPC's per-connection
  // stream limit stays out of the way).
  std::vector<std::unique_ptr<v1::Compensation::Stub>> stubs;
  for (int c = 0; c < 10; ++c) {
    grpc::ChannelArguments args;
    args.SetInt("gyrocomp.bench.channel", c);
    stubs.push_back(v1::Compensation::NewStub(
        grpc::CreateCustomChannel(o.target, grpc::InsecureChannelCredentials(), args)));
    OpenStream warm;  // connect before measuring
    Open(*stubs.back(), Serial(0), &warm);
    Close(&warm);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const long rss1 = o.server_pid > 0 ? ProcessRssKib(o.server_pid) : 0;
  std::vector<OpenStream> streams(static_cast<std::size_t>(o.open_streams));
  int opened = 0;
  for (int k = 0; k < o.open_streams; ++k) {
    if (Open(*stubs[static_cast<std::size_t>(k % 10)], Serial(k % cached),
             &streams[static_cast<std::size_t>(k)])) {
      ++opened;
    }
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  if (o.server_pid > 0) {
    PrintRss("open streams", rss1, ProcessRssKib(o.server_pid), opened);
  }
  for (OpenStream& s : streams) {
    if (s.rw != nullptr) Close(&s);
  }
  return opened == o.open_streams ? 0 : 1;
}

}  // namespace
}  // namespace gyrocomp::bench

int main(int argc, char** argv) {
  gyrocomp::bench::FleetOptions o;
  CLI::App app{
      "gyrocomp-registry-fleet: registry latencies and server memory at fleet "
      "scale"};
  app.add_option("--target", o.target, "host:port of gyrocomp-server");
  app.add_option("--gyros", o.gyros, "gyros in the registry")->check(CLI::PositiveNumber);
  app.add_option("--versions", o.versions, "versions per gyro")->check(CLI::PositiveNumber);
  app.add_option("--calls", o.calls, "calls per latency phase")->check(CLI::PositiveNumber);
  app.add_option("--cached-models", o.cached_models, "distinct models to load");
  app.add_option("--open-streams", o.open_streams, "streams to hold open at once");
  app.add_option("--server-pid", o.server_pid, "server process for the RSS figures");
  CLI11_PARSE(app, argc, argv);
  return gyrocomp::bench::Run(o);
}
