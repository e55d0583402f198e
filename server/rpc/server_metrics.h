#ifndef GYROCOMP_SERVER_RPC_SERVER_METRICS_H_
#define GYROCOMP_SERVER_RPC_SERVER_METRICS_H_

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "prometheus/counter.h"
#include "prometheus/family.h"
#include "prometheus/gauge.h"
#include "prometheus/histogram.h"
#include "prometheus/registry.h"
#include "registry/model_registry.h"
#include "server/engine/engine.h"
#include "server/metrics/status_code_counts.h"

namespace gyrocomp {

// The server's Prometheus metrics, exposed through prometheus-cpp:
//  - per RPC, with the names and labels gRPC dashboards use
//    (go-grpc-prometheus): grpc_server_started_total,
//    grpc_server_handled_total{grpc_code} (grpc-go's code names: OK,
//    NotFound, Unavailable, ...), grpc_server_handling_seconds
//    (histogram), labelled grpc_type (unary, client_stream, server_stream,
//    bidi_stream), grpc_service and grpc_method; plus
//    gyrocomp_rpc_errors_total (calls whose code is not OK) and
//    gyrocomp_rpc_in_flight, with the same labels (filled by
//    MetricsInterceptor);
//  - samples compensated and open streams (filled by the reactors);
//  - read at scrape time: the engine's training queue, training durations
//    and outcomes, model cache hits and misses, the registry's size and
//    reachability, gyrocomp_build_info and the process_* metrics.
//
// Thread-safe. ForMethod() takes a mutex once per call; recording is
// prometheus-cpp's (atomic counters and gauges, a mutex per histogram
// observation).
class ServerMetrics {
 public:
  ServerMetrics();

  // The series of one method ("/gyrocomp.v1.Compensation/Compensate") and
  // call type.
  class Method {
   public:
    void Started() { started_->Increment(); }
    // One finished call: its canonical code (0..16; others count as
    // UNKNOWN) and duration.
    void Handled(int code, double duration_s);
    prometheus::Gauge& in_flight() { return *in_flight_; }

   private:
    friend class ServerMetrics;
    ServerMetrics* metrics_ = nullptr;
    std::map<std::string, std::string> labels_;
    prometheus::Counter* started_ = nullptr;
    prometheus::Counter* errors_ = nullptr;
    prometheus::Histogram* handling_s_ = nullptr;
    prometheus::Gauge* in_flight_ = nullptr;
    // Created at the first call with that code; prometheus-cpp's Family::Add
    // answers the same counter for the same labels, so a race only stores
    // one pointer twice.
    std::array<std::atomic<prometheus::Counter*>, StatusCodeCounts::kNumCodes> handled_{};
  };
  // `grpc_type` as above.
  Method& ForMethod(const std::string& full_name, const std::string& grpc_type);

  // The stream kinds counted by open_streams.
  enum class Stream { kTrain, kCompensate, kEvaluate };

  // Counts one open stream of `kind` from construction to destruction; a
  // reactor holds one, so a leaked reactor shows as a stream that never
  // closes.
  class OpenStream {
   public:
    OpenStream(ServerMetrics* metrics, Stream kind);
    ~OpenStream() { Close(); }
    OpenStream(const OpenStream&) = delete;
    OpenStream& operator=(const OpenStream&) = delete;

    // Counts the stream as closed now (once; the destructor then does
    // nothing). A reactor that outlives its call, e.g. until a pending
    // timer fires, closes it when the call is done, while the server and
    // its metrics surely still exist.
    void Close();

   private:
    std::atomic<std::int64_t>* gauge_;  // null once closed
  };

  void AddSamplesCompensated(std::int64_t n) {
    samples_compensated_.fetch_add(n, std::memory_order_relaxed);
  }
  std::int64_t open_streams(Stream kind) const;

  // Where gyrocomp_registry_up comes from: true while the registry answers
  // (server/rpc/registry_health.h). Without one the family has no sample.
  void SetRegistryUp(std::function<bool()> registry_up) { registry_up_ = std::move(registry_up); }

  // The exposition text: everything above plus the numbers of the engine's
  // parts (training queue, model cache, and the registry's
  // ModelRegistry::Size) read now.
  std::string Render(Engine& engine) const;

 private:
  std::shared_ptr<prometheus::Registry> registry_;
  prometheus::Family<prometheus::Counter>& started_family_;
  prometheus::Family<prometheus::Counter>& handled_family_;
  prometheus::Family<prometheus::Counter>& errors_family_;
  prometheus::Family<prometheus::Histogram>& handling_family_;
  prometheus::Family<prometheus::Gauge>& in_flight_family_;

  mutable std::mutex methods_mu_;
  std::map<std::string, std::unique_ptr<Method>> methods_;  // by type and name
  std::atomic<std::int64_t> samples_compensated_{0};
  std::atomic<std::int64_t> open_streams_[3] = {};
  std::function<bool()> registry_up_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_RPC_SERVER_METRICS_H_
