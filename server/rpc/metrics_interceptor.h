#ifndef GYROCOMP_SERVER_RPC_METRICS_INTERCEPTOR_H_
#define GYROCOMP_SERVER_RPC_METRICS_INTERCEPTOR_H_

#include <grpcpp/support/server_interceptor.h>

#include <functional>

#include "server/rpc/server_metrics.h"

namespace gyrocomp {

// A server interceptor on every call: counts it in flight from arrival to
// the end, and when the status goes out records its code and duration in
// ServerMetrics and logs one structured line (event=rpc.end: method, peer,
// code, duration; never metadata, so never a token). Streams and failed
// calls are logged at info, successful unary calls at debug. A call that
// ends without sending a status (the client went away first) counts as
// CANCELLED. A call that ends UNAVAILABLE or INTERNAL (what a registry that
// cannot be reached answers) also calls `on_server_error`, so the health
// probe runs at once (server/rpc/registry_health.h).
//
// Thread-safe; the factory outlives the server (it is owned by the
// ServerBuilder, which hands it to the server).
class MetricsInterceptorFactory : public grpc::experimental::ServerInterceptorFactoryInterface {
 public:
  // REQUIRES: metrics outlives every call; on_server_error (may be empty)
  // is thread-safe and cheap.
  MetricsInterceptorFactory(ServerMetrics* metrics, std::function<void()> on_server_error)
      : metrics_(metrics), on_server_error_(std::move(on_server_error)) {}

  grpc::experimental::Interceptor* CreateServerInterceptor(
      grpc::experimental::ServerRpcInfo* info) override;

 private:
  ServerMetrics* const metrics_;
  const std::function<void()> on_server_error_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_RPC_METRICS_INTERCEPTOR_H_
