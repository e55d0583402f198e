#ifndef GYROCOMP_CORE_BASE_PRIVATE_FILE_H_
#define GYROCOMP_CORE_BASE_PRIVATE_FILE_H_

#include <string>

#include "absl/status/status.h"

namespace gyrocomp {

// A file that holds a secret (the bearer tokens file, the TLS private key).
struct SecretFile {
  std::string path;
  std::string what;        // e.g. "tokens file", named first in the message
  std::string secret;      // what group or others could read, e.g. "the bearer tokens"
  std::string allow_flag;  // the server flag that only warns instead; empty: none
};

// OK when only the owner may read or write the file (mode 0600, 0400 ...).
// FAILED_PRECONDITION naming the file, its mode, the secret and the fixes
// ("chmod 600 PATH", and file.allow_flag when there is one) when group or
// others have any permission on it. NOT_FOUND naming the file and errno's
// text when it cannot be looked at. Follows a symbolic link (the mode
// checked is the target's, which is what open() reads).
//
// Thread safety: stateless.
absl::Status CheckPrivateFileMode(const SecretFile& file);

// The same check for a file already open or stat'ed: `mode` is its st_mode.
absl::Status CheckPrivateMode(unsigned mode, const SecretFile& file);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_BASE_PRIVATE_FILE_H_
