#include "core/data/format_double.h"

#include <charconv>
#include <string>

namespace gyrocomp {

void AppendDouble(double value, std::string* out) {
  // 24 characters hold any shortest double: sign, 17 digits, point, "e-308".
  char buffer[32];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out->append(buffer, result.ptr);
}

std::string FormatDouble(double value) {
  std::string text;
  AppendDouble(value, &text);
  return text;
}

}  // namespace gyrocomp
