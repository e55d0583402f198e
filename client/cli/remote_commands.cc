#include "client/cli/commands.h"

namespace gyrocomp::cli {

// Remote verbs arrive with the client library.
void AddRemoteCommands(CLI::App& /*app*/, int* /*exit_code*/) {}

}  // namespace gyrocomp::cli
