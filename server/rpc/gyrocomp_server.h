#ifndef GYROCOMP_SERVER_RPC_GYROCOMP_SERVER_H_
#define GYROCOMP_SERVER_RPC_GYROCOMP_SERVER_H_

#include <grpcpp/grpcpp.h>

#include <chrono>
#include <memory>
#include <mutex>

#include "absl/status/statusor.h"
#include "server/engine/client_stream_quota.h"
#include "server/engine/engine.h"
#include "server/engine/open_streams.h"
#include "server/metrics/metrics_http_server.h"
#include "server/rpc/auth.h"
#include "server/rpc/compensation_service.h"
#include "server/rpc/monitoring_service.h"
#include "server/rpc/registry_health.h"
#include "server/rpc/registry_service.h"
#include "server/rpc/server_info_service.h"
#include "server/rpc/server_metrics.h"
#include "server/rpc/server_options.h"

namespace gyrocomp {

// A running gyrocomp server: the registry, the engine, the Compensation,
// Registry and ServerInfo services, the standard grpc.health.v1 health
// service (following the registry: server/rpc/registry_health.h) and server
// reflection, on one listening port (plaintext or TLS / mutual TLS).
//
// Thread-safe.
class GyrocompServer {
 public:
  // Opens the registry, loads the tokens, listens and starts serving.
  // INVALID_ARGUMENT for bad options; NOT_FOUND for unreadable TLS or
  // tokens files; FAILED_PRECONDITION when there is no tokens file and the
  // address is not loopback, or when group or others may read the tokens
  // file or the TLS key (unless the matching allow_readable_* option is
  // set: then a warning line); UNAVAILABLE when the address cannot be bound;
  // the registry's error when it cannot be opened. Each error carries its
  // StartStage (server/rpc/server_exit_codes.h) for the exit code.
  //
  // The health service follows the registry from then on
  // (server/rpc/registry_health.h), probing it every
  // options.health_check_interval_s.
  static absl::StatusOr<std::unique_ptr<GyrocompServer>> Start(const ServerOptions& options);

  // Shutdown(0) if it was not called.
  ~GyrocompServer();

  // The port actually listened on (useful with port 0).
  int port() const { return port_; }
  // The metrics endpoint's port; 0 without --metrics-listen.
  int metrics_port() const { return metrics_http_ == nullptr ? 0 : metrics_http_->port(); }
  const ServerMetrics& metrics() const { return metrics_; }
  Engine& engine() { return *engine_; }
  const Authorizer& authorizer() const { return *authorizer_; }
  // The Compensate streams open now (the console's Live page reads them).
  OpenStreams& open_streams() { return *open_streams_; }

  // Health says NOT_SERVING from now on (for good), and the listener still
  // takes calls for `drain`, so load balancers see the server leave before
  // it stops accepting. Then call Shutdown.
  void Drain(std::chrono::milliseconds drain);

  // Health says NOT_SERVING; stops accepting calls, lets in-flight calls run up to `grace`, cancels
  // the rest (trainings stop and store nothing), waits for the workers and
  // closes the registry. Idempotent.
  void Shutdown(std::chrono::milliseconds grace);

 private:
  GyrocompServer() = default;

  std::mutex shutdown_mu_;
  bool shut_down_ = false;
  int port_ = 0;
  ServerMetrics metrics_;
  std::unique_ptr<Authorizer> authorizer_;
  std::unique_ptr<ClientStreamQuota> stream_quota_;
  std::unique_ptr<OpenStreams> open_streams_ = std::make_unique<OpenStreams>();
  std::unique_ptr<Engine> engine_;
  std::unique_ptr<AlarmHub::Subscription> alarm_log_;  // goes before engine_
  std::unique_ptr<CompensationService> compensation_;
  std::unique_ptr<RegistryService> registry_service_;
  std::unique_ptr<MonitoringService> monitoring_;
  std::unique_ptr<ServerInfoService> server_info_;
  std::unique_ptr<grpc::Server> server_;
  std::unique_ptr<RegistryHealth> health_;
  std::unique_ptr<MetricsHttpServer> metrics_http_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_RPC_GYROCOMP_SERVER_H_
