#ifndef GYROCOMP_SERVER_RPC_SERVER_METRICS_H_
#define GYROCOMP_SERVER_RPC_SERVER_METRICS_H_

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "registry/model_registry.h"
#include "server/engine/engine.h"
#include "server/metrics/histogram.h"
#include "server/metrics/status_code_counts.h"

namespace gyrocomp {

// The server's Prometheus metrics: per-RPC calls by code, latency and calls
// in flight (filled by MetricsInterceptor), samples compensated and open
// streams (filled by the reactors), and, read at scrape time, the engine's
// training queue, training durations and outcomes, model cache hits and
// misses, the registry's size on disk and the process's memory.
//
// Thread-safe. Recording is lock-free except ForMethod(), which takes a
// mutex once per call.
class ServerMetrics {
 public:
  // Per method ("/gyrocomp.v1.Compensation/Compensate").
  struct Method {
    StatusCodeCounts calls;  // finished calls by status code
    Histogram latency_s{Histogram::LatencyBoundsS()};
    std::atomic<std::int64_t> in_flight{0};
  };
  Method& ForMethod(const std::string& full_name);

  // The stream kinds counted by open_streams.
  enum class Stream { kTrain, kCompensate, kEvaluate };

  // Counts one open stream of `kind` from construction to destruction; a
  // reactor holds one, so a leaked reactor shows as a stream that never
  // closes.
  class OpenStream {
   public:
    OpenStream(ServerMetrics* metrics, Stream kind);
    ~OpenStream();
    OpenStream(const OpenStream&) = delete;
    OpenStream& operator=(const OpenStream&) = delete;

   private:
    std::atomic<std::int64_t>* gauge_;
  };

  void AddSamplesCompensated(std::int64_t n) {
    samples_compensated_.fetch_add(n, std::memory_order_relaxed);
  }
  std::int64_t open_streams(Stream kind) const;

  // The exposition text: everything above plus the engine's and the
  // registry's numbers (ModelRegistry::Size) read now.
  std::string Render(const Engine& engine, ModelRegistry& registry) const;

 private:
  mutable std::mutex methods_mu_;
  std::map<std::string, std::unique_ptr<Method>> methods_;
  std::atomic<std::int64_t> samples_compensated_{0};
  std::atomic<std::int64_t> open_streams_[3] = {};
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_RPC_SERVER_METRICS_H_
