#include "core/base/tokens_file.h"

#include "absl/strings/ascii.h"
#include "absl/strings/str_split.h"

namespace gyrocomp {

bool IsTokenRole(absl::string_view role) {
  return role == "station" || role == "navigation" || role == "admin";
}

std::vector<TokensFileLine> SplitTokensFile(absl::string_view text) {
  std::vector<TokensFileLine> lines;
  int line_number = 0;
  for (absl::string_view line : absl::StrSplit(text, '\n')) {
    ++line_number;
    line = absl::StripAsciiWhitespace(line);
    if (line.empty() || line[0] == '#') continue;
    lines.push_back({line_number, absl::StrSplit(line, absl::ByAnyChar(" \t"), absl::SkipEmpty())});
  }
  return lines;
}

SecretFile TokensFileSecret(const std::string& path, const std::string& allow_flag) {
  return {
      .path = path, .what = "tokens file", .secret = "the bearer tokens", .allow_flag = allow_flag};
}

absl::Status CheckTokensFileMode(const std::string& path) {
  return CheckPrivateFileMode(TokensFileSecret(path, "--allow-readable-tokens-file"));
}

}  // namespace gyrocomp
