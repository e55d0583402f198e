#include "core/base/serial.h"

#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace gyrocomp {

std::string QuotedName(const std::string& name) {
  const std::string shown =
      name.size() > kMaxSerialBytes ? name.substr(0, kMaxSerialBytes) + "..." : name;
  return absl::StrCat("\"", absl::CHexEscape(shown), "\"");
}

absl::Status ValidateSerial(const std::string& serial) {
  if (serial.empty()) return absl::InvalidArgumentError("serial is empty");
  if (serial.size() > kMaxSerialBytes) {
    return absl::InvalidArgumentError(absl::StrCat("serial ", QuotedName(serial), " is ",
                                                   serial.size(), " bytes long; at most ",
                                                   kMaxSerialBytes, " allowed"));
  }
  for (std::size_t i = 0; i < serial.size(); ++i) {
    const auto byte = static_cast<unsigned char>(serial[i]);
    if (byte < 0x21 || byte > 0x7E) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "serial %s: byte %d is 0x%02X; only printable ASCII 0x21..0x7E is allowed "
          "(no spaces, control or other non-printable characters)",
          QuotedName(serial), i, byte));
    }
  }
  return absl::OkStatus();
}

absl::Status CheckPrintableField(const std::string& value, absl::string_view field,
                                 std::size_t max_bytes) {
  if (value.size() > max_bytes) {
    return absl::InvalidArgumentError(
        absl::StrCat(field, " is ", value.size(), " bytes long; at most ", max_bytes, " allowed"));
  }
  for (std::size_t i = 0; i < value.size(); ++i) {
    const auto byte = static_cast<unsigned char>(value[i]);
    if (byte < 0x20 || byte == 0x7F) {
      return absl::InvalidArgumentError(absl::StrCat(field, " \"",
                                                     absl::CHexEscape(value.substr(0, 64)),
                                                     "\": byte ", i, " is a control character"));
    }
  }
  return absl::OkStatus();
}

}  // namespace gyrocomp
