// ValidateSerial and ValidateAlias (declared in registry/model_registry.h).

#include <cstddef>
#include <string>

#include "absl/strings/ascii.h"
#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "registry/model_registry.h"

namespace gyrocomp {
namespace {

constexpr std::size_t kMaxNameBytes = 64;

// Quotes a possibly hostile name for an error message without letting
// control characters through.
std::string Quoted(const std::string& name) {
  std::string shown = name.size() > kMaxNameBytes
                          ? name.substr(0, kMaxNameBytes) + "..."
                          : name;
  return absl::StrCat("\"", absl::CHexEscape(shown), "\"");
}

bool IsAliasChar(char c) {
  return absl::ascii_isalnum(static_cast<unsigned char>(c)) || c == '_' ||
         c == '.' || c == '-';
}

}  // namespace

absl::Status ValidateSerial(const std::string& serial) {
  if (serial.empty()) return absl::InvalidArgumentError("serial is empty");
  if (serial.size() > kMaxNameBytes) {
    return absl::InvalidArgumentError(
        absl::StrCat("serial ", Quoted(serial), " is ", serial.size(),
                     " bytes long; at most ", kMaxNameBytes, " allowed"));
  }
  for (std::size_t i = 0; i < serial.size(); ++i) {
    const auto byte = static_cast<unsigned char>(serial[i]);
    if (byte < 0x21 || byte > 0x7E) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "serial %s: byte %d is 0x%02X; only printable ASCII 0x21..0x7E "
          "(no spaces or control characters) is allowed",
          Quoted(serial), i, byte));
    }
  }
  return absl::OkStatus();
}

absl::Status ValidateAlias(const std::string& alias) {
  if (alias.empty()) return absl::InvalidArgumentError("alias is empty");
  if (alias.size() > kMaxNameBytes) {
    return absl::InvalidArgumentError(
        absl::StrCat("alias ", Quoted(alias), " is ", alias.size(),
                     " bytes long; at most ", kMaxNameBytes, " allowed"));
  }
  if (!absl::ascii_isalpha(static_cast<unsigned char>(alias[0]))) {
    return absl::InvalidArgumentError(
        absl::StrCat("alias ", Quoted(alias),
                     " must start with a letter (numbers are versions)"));
  }
  for (std::size_t i = 0; i < alias.size(); ++i) {
    if (!IsAliasChar(alias[i])) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "alias %s: byte %d is 0x%02X; only [A-Za-z0-9_.-] is allowed",
          Quoted(alias), i, static_cast<unsigned char>(alias[i])));
    }
  }
  if (alias == "latest") {
    return absl::InvalidArgumentError(
        "alias \"latest\" is reserved: it selects the newest version");
  }
  return absl::OkStatus();
}

}  // namespace gyrocomp
