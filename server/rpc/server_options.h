#ifndef GYROCOMP_SERVER_RPC_SERVER_OPTIONS_H_
#define GYROCOMP_SERVER_RPC_SERVER_OPTIONS_H_

#include <cstdint>
#include <string>

#include "absl/status/statusor.h"
#include "server/engine/engine.h"

namespace gyrocomp {

// Everything gyrocomp-server can be told, with its default. The same
// settings come from flags or from a config file (server/README.md).
struct ServerOptions {
  // host:port to listen on; port 0 picks a free port (see --port-file).
  std::string listen = "127.0.0.1:50051";
  // SQLite registry file (created with its directory when missing).
  std::string registry_path = "./var/registry.db";
  // PEM server certificate chain and private key: both or neither. With
  // neither the server speaks plaintext.
  std::string tls_cert_path;
  std::string tls_key_path;
  // PEM CA bundle: when set, clients must present a certificate it signed
  // (mutual TLS). Requires tls_cert_path.
  std::string tls_client_ca_path;
  // Bearer tokens file (see server/rpc/auth.h). Without one every call is
  // allowed, which the server accepts only on a loopback address.
  std::string tokens_path;
  // The tokens file must not be readable or writable by group or others
  // (mode 0600 or 0400): otherwise the server refuses to start. With this
  // set it only warns, for a file that must be shared through a group, e.g.
  // a container bind mount owned by another uid.
  bool allow_readable_tokens_file = false;
  // The same rule for the TLS private key (tls_key_path): refused at start
  // when group or others have any permission on it, unless this is set.
  bool allow_readable_tls_key = false;
  // The most streams (Train, Compensate, Evaluate together) one client may
  // have open at once; one more is RESOURCE_EXHAUSTED. A client is its
  // token's name, else its certificate's CN, else its address
  // (server/rpc/client_identity.h).
  std::int64_t max_streams_per_client = 256;
  // Largest message received or sent, bytes; a bigger one is
  // RESOURCE_EXHAUSTED.
  int max_message_bytes = 64 * 1024 * 1024;
  // Engine settings: worker pool, queue, cache and per-call limits.
  EngineOptions engine;
  // On SIGINT/SIGTERM: seconds in-flight calls may still run before they
  // are cancelled.
  double shutdown_grace_s = 10.0;
  // trace, debug, info, warn, error, critical, off (any case; parsed to
  // lower case; another name is a usage error naming these).
  std::string log_level = "info";
  // "text" (one line per event: UTC RFC 3339 time, level, logfmt fields) or
  // "json" (one JSON object per line); both go to stderr
  // (server/rpc/log_setup.h).
  std::string log_format = "text";
  // Seconds between two registry probes that keep grpc.health.v1 in step
  // with the registry (server/rpc/registry_health.h); a call that fails
  // with UNAVAILABLE or INTERNAL probes at once.
  double health_check_interval_s = 5.0;
  // On SIGINT/SIGTERM: seconds the health service reports NOT_SERVING
  // while the listener still takes calls, so load balancers take the
  // server out of rotation before it stops accepting (then
  // shutdown_grace_s).
  double drain_s = 0.0;
  // host:port of the Prometheus metrics endpoint (GET /metrics over HTTP);
  // empty: none. Port 0 picks a free one (see metrics_port_file).
  std::string metrics_listen;
  // When set, the metrics port is written there once it listens.
  std::string metrics_port_file;
  // host:port of the web console and its JSON API (server/http/); empty:
  // none. It speaks TLS with the same certificate as the gRPC port when one
  // is set and takes the same bearer tokens. Port 0 picks a free one (see
  // http_port_file).
  std::string http_listen;
  // When set, the console's port is written there once it listens.
  std::string http_port_file;
  // When set, the selected port is written there (decimal, newline) once
  // the server listens.
  std::string port_file;
};

// Result of parsing the command line: options, or "exit now" after --help,
// --version (exit_code 0) or a usage error (the message is already printed;
// exit_code kServerExitConfig, server/rpc/server_exit_codes.h).
struct ParsedCommandLine {
  ServerOptions options;
  bool exit_now = false;
  int exit_code = 0;
};

// Parses gyrocomp-server's flags. --config FILE reads the same settings
// from a file of "key = value" lines (keys are the long flag names without
// dashes, e.g. `listen = 0.0.0.0:50051`, `tls-cert = /etc/gyro/cert.pem`;
// '#' starts a comment). Every setting but --config can also come from an
// environment variable (ServerEnvName: GYROCOMP_LISTEN, GYROCOMP_TLS_CERT,
// ...; an empty value counts as unset). Precedence: command line, then the
// environment, then the config file, then the default (so `docker run -e`
// overrides a mounted config file).
ParsedCommandLine ParseCommandLine(int argc, const char* const* argv);

// The environment variable of the long flag `flag` (without dashes):
// "GYROCOMP_" + upper case with '-' as '_', e.g. "max-batch-samples" ->
// "GYROCOMP_MAX_BATCH_SAMPLES". Empty for "help" and "config", which have
// none.
std::string ServerEnvName(const std::string& flag);

// True when `listen` names a loopback address (127.0.0.0/8, ::1,
// localhost) or a unix socket.
bool IsLoopbackAddress(const std::string& listen);

// Cross-field checks (TLS pairs, positive limits). INVALID_ARGUMENT naming
// the setting.
absl::Status ValidateServerOptions(const ServerOptions& options);

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_RPC_SERVER_OPTIONS_H_
