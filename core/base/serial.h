#ifndef GYROCOMP_CORE_BASE_SERIAL_H_
#define GYROCOMP_CORE_BASE_SERIAL_H_

// The one rule for a gyro's serial number, shared by the registry, the
// server, the simulator and the CLI, and the quoting of names from the
// outside in error messages.

#include <cstddef>
#include <string>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"

namespace gyrocomp {

inline constexpr std::size_t kMaxSerialBytes = 64;

// Serial numbers: 1..kMaxSerialBytes bytes of printable ASCII (0x21..0x7E:
// no spaces or control characters). INVALID_ARGUMENT naming the problem
// (empty; the length; the first bad byte's index and value) otherwise.
// Thread safety: stateless.
absl::Status ValidateSerial(const std::string& serial);

// A free-text name from the outside (a station id): at most `max_bytes`
// bytes and no control characters (0x00..0x1F, 0x7F); spaces and UTF-8 are
// fine. INVALID_ARGUMENT naming `field` and the length or the first bad
// byte otherwise.
absl::Status CheckPrintableField(const std::string& value, absl::string_view field,
                                 std::size_t max_bytes);

// `name` in double quotes for an error message: C-escaped, so control
// characters cannot reach a terminal or log, and cut after kMaxSerialBytes
// bytes with "..." appended.
std::string QuotedName(const std::string& name);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_BASE_SERIAL_H_
