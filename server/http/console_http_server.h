#ifndef GYROCOMP_SERVER_HTTP_CONSOLE_HTTP_SERVER_H_
#define GYROCOMP_SERVER_HTTP_CONSOLE_HTTP_SERVER_H_

#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "absl/status/statusor.h"
#include "server/http/console_api.h"
#include "server/rpc/gyrocomp_server.h"
#include "server/rpc/server_options.h"

namespace httplib {
class Server;
}

namespace gyrocomp {

// The web console's HTTP(S) listener (docs/CONSOLE.md): the pages of web/
// (compiled in) and the JSON API under /api/v1/ (docs/API.md), on its own
// thread pool apart from the gRPC threads. It uses the gRPC port's TLS
// certificate and key (and client CA) when set and the same tokens and
// roles (server/http/http_auth.h).
//
// Thread-safe.
class ConsoleHttpServer {
 public:
  // Listens on options.http_listen ("host:port"; port 0 picks a free one)
  // for `server`. INVALID_ARGUMENT for an address without a port;
  // FAILED_PRECONDITION for a non-loopback address while `server` has no
  // tokens (every call would be allowed); NOT_FOUND / INVALID_ARGUMENT when
  // the TLS files cannot be used; UNAVAILABLE when it cannot be bound.
  // REQUIRES: `server` outlives this (Stop() before its Shutdown()).
  static absl::StatusOr<std::unique_ptr<ConsoleHttpServer>> Start(const ServerOptions& options,
                                                                  GyrocompServer& server);

  ~ConsoleHttpServer();

  int port() const { return port_; }

  // Ends the Live streams, stops listening and joins the threads.
  // Idempotent.
  void Stop();

 private:
  ConsoleHttpServer(Engine* engine, OpenStreams* streams);
  void Route(const Authorizer& authorizer, bool tls);

  ConsoleApi api_;
  std::unique_ptr<httplib::Server> http_;
  std::thread thread_;
  std::atomic<bool> stopping_{false};
  int port_ = 0;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_HTTP_CONSOLE_HTTP_SERVER_H_
