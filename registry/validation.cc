// ValidateAlias (declared in registry/model_registry.h).

#include <cstddef>
#include <string>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/base/serial.h"
#include "registry/model_registry.h"

namespace gyrocomp {
namespace {

constexpr std::size_t kMaxNameBytes = 64;

bool IsAliasChar(char c) {
  return absl::ascii_isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-';
}

}  // namespace

absl::Status ValidateAlias(const std::string& alias) {
  if (alias.empty()) return absl::InvalidArgumentError("alias is empty");
  if (alias.size() > kMaxNameBytes) {
    return absl::InvalidArgumentError(absl::StrCat("alias ", QuotedName(alias), " is ",
                                                   alias.size(), " bytes long; at most ",
                                                   kMaxNameBytes, " allowed"));
  }
  if (!absl::ascii_isalpha(static_cast<unsigned char>(alias[0]))) {
    return absl::InvalidArgumentError(absl::StrCat(
        "alias ", QuotedName(alias), " must start with a letter (numbers are versions)"));
  }
  for (std::size_t i = 0; i < alias.size(); ++i) {
    if (!IsAliasChar(alias[i])) {
      return absl::InvalidArgumentError(
          absl::StrFormat("alias %s: byte %d is 0x%02X; only [A-Za-z0-9_.-] is allowed",
                          QuotedName(alias), i, static_cast<unsigned char>(alias[i])));
    }
  }
  if (alias == "latest") {
    return absl::InvalidArgumentError(
        "alias \"latest\" is reserved: it selects the newest version");
  }
  return absl::OkStatus();
}

}  // namespace gyrocomp
