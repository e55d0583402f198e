#include "server/rpc/server_options.h"

#include <iostream>

#include "CLI/CLI.hpp"
#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"

namespace gyrocomp {

ParsedCommandLine ParseCommandLine(int argc, const char* const* argv) {
  ParsedCommandLine out;
  ServerOptions& o = out.options;
  StreamLimits& limits = o.engine.limits;
  CLI::App app{
      "gyrocomp-server: trains, serves and stores per-gyro bias compensation "
      "models"};
  app.set_config("--config", "", "read settings from a file of 'key = value' lines");
  app.add_option("--listen", o.listen, "host:port to listen on (port 0: any free port)")
      ->capture_default_str();
  app.add_option("--registry", o.registry_path, "registry: an SQLite file path, or postgresql://user@host:port/dbname for a registry shared by several servers")->capture_default_str();
  app.add_option("--tls-cert", o.tls_cert_path, "PEM server certificate chain");
  app.add_option("--tls-key", o.tls_key_path, "PEM server private key (mode 0600 or 0400)");
  app.add_flag("--allow-readable-tls-key", o.allow_readable_tls_key,
               "only warn when group or others may read the TLS key (default: refuse)");
  app.add_option("--tls-client-ca", o.tls_client_ca_path,
                 "PEM CA bundle; clients must present a certificate it signed (mTLS)");
  app.add_option("--tokens", o.tokens_path, "bearer tokens file: lines 'TOKEN ROLE NAME'");
  app.add_flag("--allow-readable-tokens-file", o.allow_readable_tokens_file,
               "only warn when group or others may read the tokens file (default: refuse)");
  app.add_option("--max-streams-per-client", o.max_streams_per_client,
                 "streams one client (token, certificate CN or address) may have open at once")
      ->capture_default_str();
  app.add_option("--max-message-bytes", o.max_message_bytes, "largest message, bytes")
      ->capture_default_str();
  app.add_option("--max-batch-samples", limits.max_batch_samples, "samples per batch message")
      ->capture_default_str();
  app.add_option("--max-records-per-call", limits.max_records, "records per call")
      ->capture_default_str();
  app.add_option("--max-samples-per-call", limits.max_samples, "samples per Train or Evaluate call")
      ->capture_default_str();
  app.add_option("--training-threads", o.engine.training_threads, "threads that train")
      ->capture_default_str();
  app.add_option("--training-queue", o.engine.training_queue,
                 "trainings that may wait; one more is RESOURCE_EXHAUSTED")
      ->capture_default_str();
  app.add_option("--model-cache", o.engine.model_cache_capacity, "decoded models kept in memory")
      ->capture_default_str();
  app.add_option("--shutdown-grace-s", o.shutdown_grace_s,
                 "seconds in-flight calls may run after SIGINT/SIGTERM")
      ->capture_default_str();
  app.add_option("--log-level", o.log_level, "trace|debug|info|warn|error|critical|off")
      ->capture_default_str();
  app.add_option("--port-file", o.port_file, "write the selected port to this file");
  app.add_option("--metrics-listen", o.metrics_listen,
                 "host:port of the Prometheus endpoint (HTTP GET /metrics); empty: none");
  app.add_option("--metrics-port-file", o.metrics_port_file, "write the metrics port to this file");
  app.add_option("--http-listen", o.http_listen,
                 "host:port of the web console and its JSON API (docs/CONSOLE.md); empty: none");
  app.add_option("--http-port-file", o.http_port_file, "write the console's port to this file");
  for (CLI::Option* option : app.get_options()) {
    const std::string env = ServerEnvName(option->get_single_name());
    if (!env.empty()) option->envname(env);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    out.exit_now = true;
    out.exit_code = app.exit(e);
  }
  return out;
}

std::string ServerEnvName(const std::string& flag) {
  if (flag.empty() || flag == "help" || flag == "config") return "";
  std::string env = "GYROCOMP_";
  for (char c : flag)
    env += c == '-' ? '_' : absl::ascii_toupper(static_cast<unsigned char>(c));
  return env;
}

bool IsLoopbackAddress(const std::string& listen) {
  if (absl::StartsWith(listen, "unix:")) return true;
  std::string host = listen;
  if (absl::StartsWith(host, "ipv4:")) host = host.substr(5);
  if (absl::StartsWith(host, "ipv6:")) host = host.substr(5);
  if (absl::StartsWith(host, "[")) {
    const std::size_t close = host.find(']');
    if (close == std::string::npos) return false;
    host = host.substr(1, close - 1);
  } else {
    const std::size_t colon = host.rfind(':');
    if (colon != std::string::npos) host = host.substr(0, colon);
  }
  return host == "localhost" || host == "::1" || absl::StartsWith(host, "127.");
}

absl::Status ValidateServerOptions(const ServerOptions& o) {
  if (o.listen.empty()) return absl::InvalidArgumentError("listen address is empty");
  if (o.registry_path.empty()) return absl::InvalidArgumentError("registry path is empty");
  if (o.tls_cert_path.empty() != o.tls_key_path.empty()) {
    return absl::InvalidArgumentError("--tls-cert and --tls-key go together");
  }
  if (!o.tls_client_ca_path.empty() && o.tls_cert_path.empty()) {
    return absl::InvalidArgumentError("--tls-client-ca needs --tls-cert and --tls-key");
  }
  if (o.max_message_bytes < 1024) {
    return absl::InvalidArgumentError("max-message-bytes must be at least 1024");
  }
  if (o.max_streams_per_client < 1) {
    return absl::InvalidArgumentError("max-streams-per-client must be at least 1");
  }
  const StreamLimits& l = o.engine.limits;
  if (l.max_batch_samples < 1 || l.max_records < 1 || l.max_samples < 1) {
    return absl::InvalidArgumentError("per-call limits must be at least 1");
  }
  if (o.engine.training_threads < 1) {
    return absl::InvalidArgumentError("training-threads must be at least 1");
  }
  if (o.engine.model_cache_capacity < 1) {
    return absl::InvalidArgumentError("model-cache must be at least 1");
  }
  if (!(o.shutdown_grace_s >= 0)) {
    return absl::InvalidArgumentError("shutdown-grace-s must not be negative");
  }
  return absl::OkStatus();
}

}  // namespace gyrocomp
