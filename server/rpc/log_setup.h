#ifndef GYROCOMP_SERVER_RPC_LOG_SETUP_H_
#define GYROCOMP_SERVER_RPC_LOG_SETUP_H_

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "spdlog/common.h"
#include "spdlog/formatter.h"

namespace gyrocomp {

// The level named `name` in any case: trace, debug, info, warn, error,
// critical, off. INVALID_ARGUMENT naming the valid ones otherwise (spdlog's
// own from_str answers "off" for a name it does not know).
absl::StatusOr<spdlog::level::level_enum> ParseLogLevel(const std::string& name);

// A spdlog formatter for the server's log lines, in UTC whatever the time
// zone:
//   text: 2026-12-17T22:09:02.123456Z info event=rpc.end method=... code=OK
//   json: {"time":"2026-12-17T22:09:02.123456Z","level":"info",
//          "event":"rpc.end","method":"...","code":"OK"}
// In JSON a LogEvent (server/rpc/event_log.h) contributes its members; any
// other message becomes "event":"log","message":"<text>". Levels are named
// as ParseLogLevel takes them (warn, not warning).
std::unique_ptr<spdlog::formatter> MakeLogFormatter(bool json);

// Points spdlog's default logger at stderr with MakeLogFormatter, sets the
// level and LogEvent's format, and routes gRPC's own log lines into it
// (event=grpc.log: file, line, message; gRPC's GRPC_VERBOSITY still decides
// which it writes). `format` is "text" or "json", `level` as
// ParseLogLevel; INVALID_ARGUMENT naming the setting and its valid values
// otherwise, and then nothing changes. Call once at start, before threads
// log.
absl::Status ConfigureLogging(const std::string& level, const std::string& format);

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_RPC_LOG_SETUP_H_
