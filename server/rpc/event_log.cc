#include "server/rpc/event_log.h"

#include <cstdio>

#include "absl/strings/str_cat.h"

namespace gyrocomp {
namespace {

bool NeedsQuotes(const std::string& value) {
  if (value.empty()) return true;
  for (unsigned char c : value) {
    if (c <= ' ' || c == '"' || c == '=' || c == '\\' || c == 0x7f) return true;
  }
  return false;
}

std::string Quote(const std::string& value) {
  std::string out = "\"";
  for (unsigned char c : value) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c == '\n') {
      out += "\\n";
    } else if (c < ' ' || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof(hex), "\\x%02x", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
  }
  out += '"';
  return out;
}

}  // namespace

LogEvent::LogEvent(const std::string& event) : line_(absl::StrCat("event=", event)) {}

LogEvent& LogEvent::With(const std::string& key, const std::string& value) {
  absl::StrAppend(&line_, " ", key, "=", NeedsQuotes(value) ? Quote(value) : value);
  return *this;
}

LogEvent& LogEvent::With(const std::string& key, const char* value) {
  return With(key, std::string(value));
}

LogEvent& LogEvent::With(const std::string& key, std::int64_t value) {
  absl::StrAppend(&line_, " ", key, "=", value);
  return *this;
}

LogEvent& LogEvent::With(const std::string& key, double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g", value);
  absl::StrAppend(&line_, " ", key, "=", buffer);
  return *this;
}

}  // namespace gyrocomp
