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
// Not thread-safe (one per event); the resulting line is handed to spdlog.
class LogEvent {
 public:
  explicit LogEvent(const std::string& event);

  LogEvent& With(const std::string& key, const std::string& value);
  LogEvent& With(const std::string& key, const char* value);
  LogEvent& With(const std::string& key, std::int64_t value);
  LogEvent& With(const std::string& key, double value);

  const std::string& line() const { return line_; }

 private:
  std::string line_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_RPC_EVENT_LOG_H_
