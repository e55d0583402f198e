#include "client/cli/remote_connection.h"

#include <cmath>
#include <iostream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"
#include "client/cli/exit_codes.h"

namespace gyrocomp::cli {

void AddRemoteFlags(CLI::App* cmd, RemoteFlags* f) {
  cmd->add_option("--server", f->server,
                  "gyrocomp-server address host:port (several: comma-separated)")
      ->envname("GYROCOMP_SERVER");
  cmd->add_flag("--round-robin", f->round_robin,
                "spread calls over all servers (gRPC round_robin load "
                "balancing over the --server list or a DNS name's records)")
      ->envname("GYROCOMP_ROUND_ROBIN");
  cmd->add_option("--token", f->token, "bearer token")->envname("GYROCOMP_TOKEN");
  cmd->add_flag("--tls", f->tls, "use TLS with the system's root certificates");
  cmd->add_option("--tls-ca", f->tls_ca, "PEM root certificates for the server (implies --tls)");
  cmd->add_option("--tls-cert", f->tls_cert, "PEM client certificate for mutual TLS");
  cmd->add_option("--tls-key", f->tls_key, "PEM client private key for mutual TLS");
  cmd->add_option("--tls-server-name", f->tls_server_name,
                  "name to verify the server certificate against");
  cmd->add_option("--timeout", f->timeout_s, "deadline of each registry call, seconds")
      ->capture_default_str();
  cmd->add_flag("--json", f->json, "print machine-readable JSON on stdout");
}

absl::StatusOr<std::unique_ptr<Client>> ConnectFromFlags(const RemoteFlags& f) {
  ClientOptions options;
  for (absl::string_view part : absl::StrSplit(f.server, ',', absl::SkipWhitespace())) {
    options.addresses.emplace_back(absl::StripAsciiWhitespace(part));
  }
  if (options.addresses.empty()) {
    return absl::InvalidArgumentError(
        "no server given: use --server HOST:PORT or set GYROCOMP_SERVER");
  }
  options.token = f.token;
  options.round_robin = f.round_robin;
  if (!(f.timeout_s > 0.0) || !std::isfinite(f.timeout_s)) {
    return absl::InvalidArgumentError(
        absl::StrCat("--timeout must be positive, got ", f.timeout_s));
  }
  options.call_deadline = absl::Seconds(f.timeout_s);
  options.connect_timeout = absl::Seconds(f.timeout_s);
  if (f.tls || !f.tls_ca.empty() || !f.tls_cert.empty() || !f.tls_key.empty()) {
    absl::Status s = LoadTlsFiles(f.tls_ca, f.tls_cert, f.tls_key, &options);
    if (!s.ok()) return s;
    options.tls_server_name = f.tls_server_name;
  } else if (!f.tls_server_name.empty()) {
    return absl::InvalidArgumentError("--tls-server-name needs --tls or --tls-ca");
  }
  if (!f.json) {
    options.retry.on_retry = [](int attempt, const absl::Status& status, absl::Duration pause) {
      std::cerr << "gyrocomp: server unavailable (attempt " << attempt << ": " << status.message()
                << "); retrying in "
                << absl::FormatDuration(absl::Trunc(pause, absl::Milliseconds(1))) << '\n';
    };
  }
  return Client::Create(std::move(options));
}

int FailConnect(const absl::Status& status) {
  if (status.code() != absl::StatusCode::kInvalidArgument) return Fail(status);
  std::cerr << "gyrocomp: error: " << status.message() << '\n';
  return kExitUsage;
}

void AddSelectorFlags(CLI::App* cmd, SelectorFlags* f) {
  CLI::Option* v = cmd->add_option("--version", f->version, "model version number");
  CLI::Option* a = cmd->add_option("--alias", f->alias, "model alias (default: production)");
  CLI::Option* l = cmd->add_flag("--latest", f->latest, "the newest version");
  f->version_option = v;
  v->excludes(a)->excludes(l);
  a->excludes(l);
}

absl::StatusOr<ModelSelector> SelectorFromFlags(const SelectorFlags& f) {
  if (f.latest) return ModelSelector::Latest();
  if (!f.alias.empty()) return ModelSelector::Alias(f.alias);
  if (f.version_option != nullptr && f.version_option->count() > 0) {
    if (f.version < 1) {
      return absl::InvalidArgumentError(
          absl::StrCat("--version must be at least 1, got ", f.version));
    }
    return ModelSelector::Version(f.version);
  }
  return ModelSelector::Production();
}

}  // namespace gyrocomp::cli
