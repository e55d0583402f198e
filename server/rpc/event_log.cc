#include "server/rpc/event_log.h"

#include <atomic>
#include <cmath>
#include <cstdio>

#include "absl/strings/str_cat.h"
#include "nlohmann/json.hpp"

namespace gyrocomp {
namespace {

std::atomic<LogEventFormat> g_format{LogEventFormat::kText};

void AppendJsonMember(std::string* json, const std::string& key, const std::string& value_json) {
  absl::StrAppend(json, ",", JsonString(key), ":", value_json);
}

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

std::string JsonString(const std::string& value) {
  return nlohmann::json(value).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

void SetLogEventFormat(LogEventFormat format) { g_format.store(format); }

LogEvent::LogEvent(const std::string& event)
    : line_(absl::StrCat("event=", event)),
      json_(absl::StrCat(std::string(1, kJsonEventMarker), "\"event\":", JsonString(event))) {}

const std::string& LogEvent::line() const {
  return g_format.load(std::memory_order_relaxed) == LogEventFormat::kJson ? json_ : line_;
}

LogEvent& LogEvent::With(const std::string& key, const std::string& value) {
  absl::StrAppend(&line_, " ", key, "=", NeedsQuotes(value) ? Quote(value) : value);
  AppendJsonMember(&json_, key, JsonString(value));
  return *this;
}

LogEvent& LogEvent::With(const std::string& key, const char* value) {
  return With(key, std::string(value));
}

LogEvent& LogEvent::With(const std::string& key, std::int64_t value) {
  absl::StrAppend(&line_, " ", key, "=", value);
  AppendJsonMember(&json_, key, absl::StrCat(value));
  return *this;
}

LogEvent& LogEvent::With(const std::string& key, double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g", value);
  absl::StrAppend(&line_, " ", key, "=", buffer);
  // %.6g of a finite double is a valid JSON number ("1e-05", "4.25").
  AppendJsonMember(&json_, key, std::isfinite(value) ? std::string(buffer) : "null");
  return *this;
}

}  // namespace gyrocomp
