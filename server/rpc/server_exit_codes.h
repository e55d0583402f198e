#ifndef GYROCOMP_SERVER_RPC_SERVER_EXIT_CODES_H_
#define GYROCOMP_SERVER_RPC_SERVER_EXIT_CODES_H_

#include <string>

#include "absl/status/status.h"

namespace gyrocomp {

// Documented exit codes of gyrocomp-server (server/README.md). A supervisor
// can tell "fix the configuration" (2) from "try again later" (3, 4).
enum ServerExitCode : int {
  kServerExitOk = 0,        // stopped by SIGINT/SIGTERM, or --help / --version
  kServerExitInternal = 1,  // anything else (e.g. the port file cannot be written)
  kServerExitConfig = 2,    // bad flag, value, config file, tokens or TLS file
  kServerExitListen = 3,    // the gRPC or metrics address cannot be bound
  kServerExitRegistry = 4,  // the registry cannot be opened or reached
};

// The stage of GyrocompServer::Start that failed, carried by the returned
// status as a payload so that main can pick the exit code.
enum class StartStage { kConfig, kListen, kRegistry };

// `status` with `stage` attached. REQUIRES: !status.ok().
absl::Status WithStartStage(absl::Status status, StartStage stage);

// The exit code for a failed Start: by its stage when it has one,
// otherwise kServerExitInternal.
ServerExitCode ServerExitCodeFor(const absl::Status& status);

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_RPC_SERVER_EXIT_CODES_H_
