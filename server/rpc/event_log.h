#ifndef GYROCOMP_SERVER_RPC_EVENT_LOG_H_
#define GYROCOMP_SERVER_RPC_EVENT_LOG_H_

#include <cstdint>
#include <string>

namespace gyrocomp {

// One structured log line per event, logfmt style:
//
//   event=train.stored serial=GYRO-7 version=3 station=bench-03 code=OK
//   elapsed_s=4.2
//
// Values that are empty or hold a space, '"', '=' or a control character
// are quoted with \" and \\ escaped and control characters as \n or \xNN,
// so a serial or station name cannot forge a second line or field. What
// goes in is the caller's choice; by rule the server never puts a bearer
// token or sample values into an event (tests/server/event_log_test.cc).
//
// With SetLogEventFormat(kJson) (server/rpc/log_setup.h does it for
// --log-format json), line() is instead the event's JSON members after a
// marker byte (kJsonEventMarker): "\x1e\"event\":\"train.stored\",
// \"serial\":\"GYRO-7\",\"version\":3,...", which the JSON log formatter
// wraps with the time and level into one object; numbers stay numbers
// (non-finite ones are null) and strings are JSON-escaped.
//
// Not thread-safe (one per event); the resulting line is handed to spdlog.
class LogEvent {
 public:
  explicit LogEvent(const std::string& event);

  LogEvent& With(const std::string& key, const std::string& value);
  LogEvent& With(const std::string& key, const char* value);
  LogEvent& With(const std::string& key, std::int64_t value);
  LogEvent& With(const std::string& key, double value);

  // The logfmt line, or the JSON members in JSON mode (above).
  const std::string& line() const;

 private:
  std::string line_;
  std::string json_;
};

// What LogEvent::line() produces; kText unless set. Set it once at start,
// before any thread logs.
enum class LogEventFormat { kText, kJson };
void SetLogEventFormat(LogEventFormat format);

// First byte of a JSON-mode event line.
inline constexpr char kJsonEventMarker = '\x1e';

// `value` as a JSON string literal with its quotes; bytes that are not
// valid UTF-8 become U+FFFD.
std::string JsonString(const std::string& value);

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_RPC_EVENT_LOG_H_
