#include "server/rpc/gyrocomp_server.h"

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/health_check_service_interface.h>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "core/base/file_io.h"
#include "core/base/private_file.h"
#include "registry/registry_factory.h"
#include "server/rpc/alarm_log.h"
#include "server/rpc/event_log.h"
#include "server/rpc/metrics_interceptor.h"
#include "server/rpc/server_exit_codes.h"
#include "server/rpc/server_info_service.h"
#include "spdlog/spdlog.h"
#include "version/version.h"

namespace gyrocomp {
namespace {

constexpr const char* kServiceNames[] = {"gyrocomp.v1.Compensation", "gyrocomp.v1.Registry",
                                         "gyrocomp.v1.Monitoring"};

absl::StatusOr<std::string> ReadTlsFile(const std::string& path, const char* what) {
  absl::StatusOr<std::string> text = ReadFile(path);
  if (!text.ok()) return absl::NotFoundError(absl::StrCat("cannot read ", what, " ", path));
  return text;
}

// `mode`, a secret file's mode check, unless it is FAILED_PRECONDITION and
// `allowed`: then OK after one warning line (event `event`, accepted_by
// `flag`).
absl::Status AcceptFileMode(absl::Status mode, bool allowed, const char* event, const char* flag) {
  if (mode.ok() || !absl::IsFailedPrecondition(mode) || !allowed) return mode;
  spdlog::warn("{}", LogEvent(event)
                         .With("message", std::string(mode.message()))
                         .With("accepted_by", flag)
                         .line());
  return absl::OkStatus();
}

absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> MakeCredentials(
    const ServerOptions& options) {
  if (options.tls_cert_path.empty()) return grpc::InsecureServerCredentials();
  absl::StatusOr<std::string> cert = ReadTlsFile(options.tls_cert_path, "TLS certificate");
  if (!cert.ok()) return cert.status();
  if (absl::Status mode = AcceptFileMode(
          CheckPrivateFileMode({.path = options.tls_key_path,
                                .what = "TLS key",
                                .secret = "the server's private key",
                                .allow_flag = "--allow-readable-tls-key"}),
          options.allow_readable_tls_key, "tls_key.readable", "--allow-readable-tls-key");
      !mode.ok()) {
    return mode;
  }
  absl::StatusOr<std::string> key = ReadTlsFile(options.tls_key_path, "TLS key");
  if (!key.ok()) return key.status();
  grpc::SslServerCredentialsOptions ssl;
  ssl.pem_key_cert_pairs.push_back({*key, *cert});
  if (!options.tls_client_ca_path.empty()) {
    absl::StatusOr<std::string> ca = ReadTlsFile(options.tls_client_ca_path, "TLS client CA");
    if (!ca.ok()) return ca.status();
    ssl.pem_root_certs = *ca;
    ssl.client_certificate_request = GRPC_SSL_REQUEST_AND_REQUIRE_CLIENT_CERTIFICATE_AND_VERIFY;
  } else {
    ssl.client_certificate_request = GRPC_SSL_DONT_REQUEST_CLIENT_CERTIFICATE;
  }
  return grpc::SslServerCredentials(ssl);
}

}  // namespace

absl::StatusOr<std::unique_ptr<GyrocompServer>> GyrocompServer::Start(
    const ServerOptions& options) {
  using Stage = StartStage;
  if (absl::Status s = ValidateServerOptions(options); !s.ok()) {
    return WithStartStage(s, Stage::kConfig);
  }
  std::unique_ptr<GyrocompServer> server(new GyrocompServer());

  if (options.tokens_path.empty()) {
    if (!IsLoopbackAddress(options.listen)) {
      return WithStartStage(absl::FailedPreconditionError(
                                absl::StrCat("refusing to listen on ", options.listen,
                                             " without a tokens file: without one every call is "
                                             "allowed, which is only done "
                                             "on a loopback address (give --tokens)")),
                            Stage::kConfig);
    }
    spdlog::warn("{}", LogEvent("tokens.none")
                           .With("message", "no tokens file: every call is allowed")
                           .With("listen", options.listen)
                           .line());
    server->authorizer_ = std::make_unique<Authorizer>(Authorizer::Open());
  } else {
    if (absl::Status mode = AcceptFileMode(CheckTokensFileMode(options.tokens_path),
                                           options.allow_readable_tokens_file, "tokens.readable",
                                           "--allow-readable-tokens-file");
        !mode.ok()) {
      return WithStartStage(mode, Stage::kConfig);
    }
    absl::StatusOr<Authorizer> authorizer = Authorizer::FromTokensFile(options.tokens_path);
    if (!authorizer.ok()) return WithStartStage(authorizer.status(), Stage::kConfig);
    spdlog::info("{}", LogEvent("tokens.loaded")
                           .With("tokens", static_cast<std::int64_t>(authorizer->num_tokens()))
                           .With("file", options.tokens_path)
                           .line());
    server->authorizer_ = std::make_unique<Authorizer>(*std::move(authorizer));
  }

  absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> credentials = MakeCredentials(options);
  if (!credentials.ok()) return WithStartStage(credentials.status(), Stage::kConfig);

  absl::StatusOr<std::unique_ptr<ModelRegistry>> registry = OpenRegistry(options.registry_path);
  if (!registry.ok()) return WithStartStage(registry.status(), Stage::kRegistry);
  server->engine_ = std::make_unique<Engine>(*std::move(registry), options.engine);
  server->alarm_log_ = LogAlarms(server->engine_->alarms());

  ServiceContext services;
  services.engine = server->engine_.get();
  services.authorizer = server->authorizer_.get();
  services.metrics = &server->metrics_;
  server->stream_quota_ = std::make_unique<ClientStreamQuota>(options.max_streams_per_client);
  services.stream_quota = server->stream_quota_.get();
  services.open_streams = server->open_streams_.get();
  server->compensation_ = std::make_unique<CompensationService>(services);
  server->registry_service_ = std::make_unique<RegistryService>(services);
  server->monitoring_ = std::make_unique<MonitoringService>(services);
  server->server_info_ = std::make_unique<ServerInfoService>(server->authorizer_.get(),
                                                             options.registry_path, absl::Now());

  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  builder.AddListeningPort(options.listen, *credentials, &server->port_);
  builder.SetMaxReceiveMessageSize(options.max_message_bytes);
  builder.SetMaxSendMessageSize(options.max_message_bytes);
  // Hours-long bench and navigation streams sit idle between batches; let
  // clients keep them alive with pings every 10 s or more (gRPC's default
  // policy allows one per 5 minutes and closes the connection otherwise).
  builder.AddChannelArgument(GRPC_ARG_HTTP2_MIN_RECV_PING_INTERVAL_WITHOUT_DATA_MS, 10000);
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_PERMIT_WITHOUT_CALLS, 1);
  // gRPC binds with SO_REUSEPORT by default: a second server of the same
  // user on this port would then silently take a share of its clients. Off,
  // a port in use makes Start fail instead.
  builder.AddChannelArgument(GRPC_ARG_ALLOW_REUSEPORT, 0);
  ModelRegistry* registry_ptr = &server->engine_->models().registry();
  const std::string location = options.registry_path;
  server->health_ = std::make_unique<RegistryHealth>(
      [registry_ptr, location] { return ProbeRegistry(*registry_ptr, location); },
      std::vector<std::string>(std::begin(kServiceNames), std::end(kServiceNames)),
      std::chrono::milliseconds(static_cast<long long>(options.health_check_interval_s * 1000.0)));
  RegistryHealth* health_monitor = server->health_.get();
  server->metrics_.SetRegistryUp([health_monitor] { return health_monitor->registry_up(); });
  std::vector<std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface>> interceptors;
  interceptors.push_back(std::make_unique<MetricsInterceptorFactory>(
      &server->metrics_, [health_monitor] { health_monitor->ProbeSoon(); }));
  builder.experimental().SetInterceptorCreators(std::move(interceptors));
  builder.RegisterService(server->compensation_.get());
  builder.RegisterService(server->registry_service_.get());
  builder.RegisterService(server->monitoring_.get());
  builder.RegisterService(server->server_info_.get());
  server->server_ = builder.BuildAndStart();
  if (server->server_ == nullptr || server->port_ == 0) {
    server->alarm_log_.reset();
    server->engine_.reset();
    return WithStartStage(absl::UnavailableError(absl::StrCat("cannot listen on ", options.listen)),
                          Stage::kListen);
  }
  if (!options.metrics_listen.empty()) {
    GyrocompServer* self = server.get();
    absl::StatusOr<std::unique_ptr<MetricsHttpServer>> http = MetricsHttpServer::Start(
        options.metrics_listen, [self] { return self->metrics_.Render(*self->engine_); });
    if (!http.ok()) {
      return WithStartStage(
          http.status(), absl::IsInvalidArgument(http.status()) ? Stage::kConfig : Stage::kListen);
    }
    server->metrics_http_ = *std::move(http);
    spdlog::info("{}", LogEvent("metrics.listening")
                           .With("address", options.metrics_listen)
                           .With("port", static_cast<std::int64_t>(server->metrics_http_->port()))
                           .line());
  }
  server->health_->Start(server->server_->GetHealthCheckService());
  spdlog::info("{}", LogEvent("server.listening")
                         .With("listen", options.listen)
                         .With("port", static_cast<std::int64_t>(server->port_))
                         .With("transport", options.tls_cert_path.empty()        ? "plaintext"
                                            : options.tls_client_ca_path.empty() ? "TLS"
                                                                                 : "mutual TLS")
                         .With("registry", RedactRegistryLocation(options.registry_path))
                         .With("version", VersionLine("gyrocomp-server"))
                         .line());
  return server;
}

GyrocompServer::~GyrocompServer() { Shutdown(std::chrono::milliseconds(0)); }

void GyrocompServer::Drain(std::chrono::milliseconds drain) {
  if (health_ != nullptr) health_->Drain();
  spdlog::info("{}", LogEvent("server.draining")
                         .With("drain_s", static_cast<double>(drain.count()) / 1000.0)
                         .line());
  std::this_thread::sleep_for(drain);
}

void GyrocompServer::Shutdown(std::chrono::milliseconds grace) {
  std::lock_guard<std::mutex> lock(shutdown_mu_);
  if (shut_down_) return;
  shut_down_ = true;
  // The endpoint reads the engine: it goes before the engine does.
  if (metrics_http_ != nullptr) metrics_http_->Stop();
  // NOT_SERVING before the listener closes; the probe thread ends here.
  if (health_ != nullptr) health_->Drain();
  if (server_ != nullptr) {
    // New trainings are refused from now on; running ones may finish
    // within the grace period.
    spdlog::info("{}", LogEvent("server.shutting_down")
                           .With("grace_s", static_cast<double>(grace.count()) / 1000.0)
                           .line());
    server_->Shutdown(std::chrono::system_clock::now() + grace);
  }
  if (engine_ != nullptr) {
    engine_->Shutdown();
    // The streams have ended: log the alarms they raised last.
    engine_->alarms().Flush().IgnoreError();
  }
  server_.reset();
  alarm_log_.reset();
  engine_.reset();  // joins the workers, then closes the registry
  spdlog::info("{}", LogEvent("server.stopped").With("message", "registry closed").line());
}

}  // namespace gyrocomp
