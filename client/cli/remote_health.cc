// gyrocomp health: the standard grpc.health.v1 check, for probes (the
// container image's HEALTHCHECK) and people.

#include <iostream>
#include <memory>

#include "client/cli/exit_codes.h"
#include "client/cli/remote_connection.h"
#include "client/cli/remote_verbs.h"
#include "nlohmann/json.hpp"

namespace gyrocomp::cli {
namespace {

struct HealthArgs {
  RemoteFlags remote;
  std::string service;
};

// Exit 0 only when SERVING; NOT_SERVING and UNKNOWN exit like an
// unreachable server (5), an unknown service like other unknown names (3).
int RunHealth(const HealthArgs& a) {
  absl::StatusOr<std::unique_ptr<Client>> client = ConnectFromFlags(a.remote);
  if (!client.ok()) return FailConnect(client.status());
  absl::StatusOr<ServingStatus> status = (*client)->CheckHealth(a.service);
  if (!status.ok()) return Fail(status.status());
  if (a.remote.json) {
    nlohmann::json j;
    j["service"] = a.service;
    j["status"] = ServingStatusName(*status);
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << ServingStatusName(*status) << '\n';
  }
  return *status == ServingStatus::kServing ? kExitOk : kExitUnavailable;
}

}  // namespace

void AddHealthCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<HealthArgs>();
  CLI::App* cmd =
      app.add_subcommand("health", "ask the server's health service; exit 0 when SERVING");
  AddRemoteFlags(cmd, &args->remote);
  cmd->add_option("--service", args->service,
                  "service name, e.g. gyrocomp.v1.Compensation (default: the "
                  "whole server)");
  cmd->callback([args, exit_code] { *exit_code = RunHealth(*args); });
}

}  // namespace gyrocomp::cli
