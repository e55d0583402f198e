#ifndef GYROCOMP_SERVER_METRICS_METRICS_HTTP_SERVER_H_
#define GYROCOMP_SERVER_METRICS_METRICS_HTTP_SERVER_H_

#include <functional>
#include <memory>
#include <string>
#include <thread>

#include "absl/status/statusor.h"

namespace httplib {
class Server;
}

namespace gyrocomp {

// A small HTTP server on its own port that answers GET /metrics with the
// text `render` returns (Prometheus text format) and 404 otherwise. It runs
// on its own two threads, apart from the gRPC threads, so a slow scraper
// cannot delay a call.
//
// Thread-safe; `render` is called from the HTTP threads, one call per
// scrape, and must be thread-safe.
class MetricsHttpServer {
 public:
  // Listens on `listen` ("host:port"; port 0 picks a free one).
  // INVALID_ARGUMENT for an address without a port, UNAVAILABLE when it
  // cannot be bound.
  static absl::StatusOr<std::unique_ptr<MetricsHttpServer>> Start(
      const std::string& listen, std::function<std::string()> render);

  // Stop().
  ~MetricsHttpServer();

  int port() const { return port_; }

  // Stops listening and joins the threads. Idempotent.
  void Stop();

 private:
  MetricsHttpServer() = default;

  std::unique_ptr<httplib::Server> http_;
  std::thread thread_;
  int port_ = 0;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_METRICS_METRICS_HTTP_SERVER_H_
