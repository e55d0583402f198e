#ifndef GYROCOMP_CLIENT_CLI_REMOTE_CONNECTION_H_
#define GYROCOMP_CLIENT_CLI_REMOTE_CONNECTION_H_

#include <memory>
#include <string>

#include "CLI/CLI.hpp"
#include "absl/status/statusor.h"
#include "client/client.h"
#include "client/model_selector.h"

namespace gyrocomp::cli {

// Flags every remote verb takes (docs/CLI_REMOTE.md):
//   --server ADDR[,ADDR...]   env GYROCOMP_SERVER
//   --token TOKEN             env GYROCOMP_TOKEN
//   --tls, --tls-ca FILE, --tls-cert FILE, --tls-key FILE, --tls-server-name
//   NAME
//   --timeout S               deadline of each registry call
//   --json                    machine-readable output on stdout
struct RemoteFlags {
  std::string server;
  bool round_robin = false;  // --round-robin
  std::string token;
  bool tls = false;
  std::string tls_ca;
  std::string tls_cert;
  std::string tls_key;
  std::string tls_server_name;
  double timeout_s = 30.0;
  bool json = false;
};

void AddRemoteFlags(CLI::App* cmd, RemoteFlags* flags);

// ClientOptions from the flags (TLS files read, addresses split at commas;
// retries are announced on stderr unless --json), then Client::Create.
// INVALID_ARGUMENT for a missing --server and bad flag values, NOT_FOUND
// for a missing certificate file.
absl::StatusOr<std::unique_ptr<Client>> ConnectFromFlags(const RemoteFlags& flags);

// Reports a ConnectFromFlags failure: a flag problem (INVALID_ARGUMENT) is
// a usage error (exit 1), anything else maps as Fail() does.
int FailConnect(const absl::Status& status);

// --version N | --alias NAME | --latest (at most one; default: alias
// production).
struct SelectorFlags {
  long long version = 0;
  std::string alias;
  bool latest = false;
  CLI::Option* version_option = nullptr;  // set by AddSelectorFlags
};
void AddSelectorFlags(CLI::App* cmd, SelectorFlags* flags);
absl::StatusOr<ModelSelector> SelectorFromFlags(const SelectorFlags& flags);

}  // namespace gyrocomp::cli

#endif  // GYROCOMP_CLIENT_CLI_REMOTE_CONNECTION_H_
