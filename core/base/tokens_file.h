#ifndef GYROCOMP_CORE_BASE_TOKENS_FILE_H_
#define GYROCOMP_CORE_BASE_TOKENS_FILE_H_

// The bearer tokens file that gyrocomp-server reads (--tokens) and
// `gyrocomp tokens add` writes (server/README.md, "Tokens and roles").
//
// Format: one caller per line, "TOKEN ROLE NAME" separated by spaces or
// tabs; leading and trailing white space is ignored, and so are blank lines
// and lines whose first character is '#'. ROLE is one of kTokenRoles. The
// file holds every caller's secret, so only its owner may read it.

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"
#include "core/base/private_file.h"

namespace gyrocomp {

inline constexpr char kTokenRoles[] = "station, navigation or admin";

// True for "station", "navigation" and "admin".
bool IsTokenRole(absl::string_view role);

// A line that is neither blank nor a comment, split into its fields (any
// number of them: the reader decides what a wrong count means).
struct TokensFileLine {
  int line_number = 0;                    // 1-based, counting every line
  std::vector<absl::string_view> fields;  // views into the text
};

// Every such line of `text`, in order. Never fails.
std::vector<TokensFileLine> SplitTokensFile(absl::string_view text);

// The tokens file at `path` as a secret file; `allow_flag` is the server
// flag that turns the mode refusal into a warning ("" where none applies).
SecretFile TokensFileSecret(const std::string& path, const std::string& allow_flag);

// CheckPrivateFileMode for the tokens file at `path`, naming the server's
// --allow-readable-tokens-file.
absl::Status CheckTokensFileMode(const std::string& path);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_BASE_TOKENS_FILE_H_
