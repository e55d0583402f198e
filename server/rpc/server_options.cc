#include "server/rpc/server_options.h"

#include <cstdlib>
#include <iostream>
#include <vector>

#include "CLI/CLI.hpp"
#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "server/rpc/server_exit_codes.h"
#include "version/version.h"

namespace gyrocomp {
namespace {

// True when args (after argv[0], up to a "--") name the long option `name`
// as "--name" or "--name=value".
bool OnCommandLine(const std::vector<std::string>& args, const std::string& name) {
  const std::string flag = "--" + name;
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--") return false;
    if (args[i] == flag || absl::StartsWith(args[i], flag + "=")) return true;
  }
  return false;
}

// The command line with every setting that has a (non-empty) environment
// variable, and is not on the command line, appended as "--name=value".
// CLI11 reads environment variables after the config file, so the config
// file would win over them; as arguments they win over it, which gives
// the order containers expect: flag, environment, config file, default.
std::vector<std::string> WithEnvironment(const CLI::App& app, int argc, const char* const* argv) {
  std::vector<std::string> args(argv, argv + argc);
  const std::size_t given = args.size();
  for (const CLI::Option* option : app.get_options()) {
    const std::string name = option->get_single_name();
    const std::string env = ServerEnvName(name);
    if (env.empty() || name == "version") continue;
    const char* value = std::getenv(env.c_str());
    if (value == nullptr || *value == '\0') continue;
    if (OnCommandLine({args.begin(), args.begin() + static_cast<std::ptrdiff_t>(given)}, name)) {
      continue;
    }
    args.push_back(absl::StrCat("--", name, "=", value));
  }
  return args;
}

}  // namespace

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
  app.add_option("--registry", o.registry_path,
                 "registry: an SQLite file path, or postgresql://user@host:port/dbname for a "
                 "registry shared by several servers")
      ->capture_default_str();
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
  app.set_version_flag("--version", VersionLine("gyrocomp-server"));
  app.add_option("--log-level", o.log_level, "trace|debug|info|warn|error|critical|off (any case)")
      ->capture_default_str()
      ->transform(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"},
                                CLI::ignore_case));
  app.add_option("--log-format", o.log_format,
                 "text (UTC time, level, logfmt fields) or json (one object a line); to stderr")
      ->capture_default_str()
      ->transform(CLI::IsMember({"text", "json"}, CLI::ignore_case));
  app.add_option("--health-check-interval-s", o.health_check_interval_s,
                 "seconds between registry probes behind grpc.health.v1")
      ->capture_default_str();
  app.add_option("--drain-s", o.drain_s,
                 "on SIGINT/SIGTERM, seconds health says NOT_SERVING before the listener closes")
      ->capture_default_str();
  app.add_option("--port-file", o.port_file, "write the selected port to this file");
  app.add_option("--metrics-listen", o.metrics_listen,
                 "host:port of the Prometheus endpoint (HTTP GET /metrics); empty: none");
  app.add_option("--metrics-port-file", o.metrics_port_file, "write the metrics port to this file");
  app.add_option("--http-listen", o.http_listen,
                 "host:port of the web console and its JSON API (docs/CONSOLE.md); empty: none");
  app.add_option("--http-port-file", o.http_port_file, "write the console's port to this file");
  // (The environment names also show in --help; CLI11 itself never reads
  // them, as every one that is set is on the command line by then.)
  for (CLI::Option* option : app.get_options()) {
    const std::string env = ServerEnvName(option->get_single_name());
    if (!env.empty()) option->envname(env);
  }
  app.name("gyrocomp-server");
  std::vector<std::string> args = WithEnvironment(app, argc, argv);
  // CLI11 parses a reversed vector without the program name.
  std::vector<std::string> reversed(args.rbegin(), args.rend() - 1);
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    out.exit_now = true;
    out.exit_code = app.exit(e) == 0 ? kServerExitOk : kServerExitConfig;
  }
  return out;
}

std::string ServerEnvName(const std::string& flag) {
  if (flag.empty() || flag == "help" || flag == "config" || flag == "version") return "";
  std::string env = "GYROCOMP_";
  for (char c : flag) env += c == '-' ? '_' : absl::ascii_toupper(static_cast<unsigned char>(c));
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
  if (!(o.health_check_interval_s > 0)) {
    return absl::InvalidArgumentError("health-check-interval-s must be positive");
  }
  if (!(o.drain_s >= 0)) return absl::InvalidArgumentError("drain-s must not be negative");
  if (o.log_format != "text" && o.log_format != "json") {
    return absl::InvalidArgumentError("log-format must be text or json");
  }
  if (!(o.shutdown_grace_s >= 0)) {
    return absl::InvalidArgumentError("shutdown-grace-s must not be negative");
  }
  return absl::OkStatus();
}

}  // namespace gyrocomp
