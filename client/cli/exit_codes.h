#ifndef GYROCOMP_CLIENT_CLI_EXIT_CODES_H_
#define GYROCOMP_CLIENT_CLI_EXIT_CODES_H_

#include "absl/status/status.h"

namespace gyrocomp::cli {

// Documented exit codes of `gyrocomp` (docs/CLI.md).
enum ExitCode : int {
  kExitOk = 0,
  kExitUsage = 1,        // bad command line, internal error
  kExitBadInput = 2,     // invalid or corrupt input data (file, record, sample)
  kExitNotFound = 3,     // unknown file, serial, version, alias, recipe
  kExitConflict = 4,     // precondition failed (alias moved meanwhile, aliased version)
  kExitUnavailable = 5,  // server unreachable or deadline exceeded
  kExitDenied = 6,       // missing/wrong token or role
  kExitExhausted = 7,    // a server limit was hit (queue full, too large)
  kExitCancelled = 8,    // interrupted
};

ExitCode ExitCodeFor(absl::StatusCode code);

// Prints "gyrocomp: error: <message>" on stderr and returns the exit code.
int Fail(const absl::Status& status);

}  // namespace gyrocomp::cli

#endif  // GYROCOMP_CLIENT_CLI_EXIT_CODES_H_
