#ifndef GYROCOMP_CLIENT_CLI_TOKENS_FILE_H_
#define GYROCOMP_CLIENT_CLI_TOKENS_FILE_H_

// Writing gyrocomp-server's bearer tokens file (server/README.md, "Tokens
// and roles"): one "TOKEN ROLE NAME" line per caller.

#include <string>

#include "absl/status/statusor.h"

namespace gyrocomp::cli {

// Appends a new caller to the tokens file at `path` and returns its token:
// 32 hex digits (128 bits) from the kernel's random source.
//
// A missing file is created with mode 0600 whatever the umask (its
// directory must exist). An existing file must already be the owner's alone:
// FAILED_PRECONDITION naming its mode when group or others have any
// permission on it (the server refuses such a file too). INVALID_ARGUMENT
// for a role other than station, navigation or admin, or a name that is
// empty, has spaces or control characters, or is already in the file;
// NOT_FOUND / UNAVAILABLE when the file cannot be opened or written.
absl::StatusOr<std::string> AddTokenToFile(const std::string& path, const std::string& role,
                                           const std::string& name);

}  // namespace gyrocomp::cli

#endif  // GYROCOMP_CLIENT_CLI_TOKENS_FILE_H_
