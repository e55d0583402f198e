#include "server/rpc/log_setup.h"

#include <grpc/support/log.h>

#include <chrono>
#include <cstdio>
#include <ctime>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "server/rpc/event_log.h"
#include "spdlog/sinks/stdout_sinks.h"
#include "spdlog/spdlog.h"

namespace gyrocomp {
namespace {

constexpr const char* kLevelNames[] = {"trace", "debug",    "info", "warn",
                                       "error", "critical", "off"};

// RFC 3339 in UTC with microseconds: 2026-12-17T22:09:02.123456Z.
void AppendUtcTime(std::chrono::system_clock::time_point time, spdlog::memory_buf_t& dest) {
  const auto micros =
      std::chrono::duration_cast<std::chrono::microseconds>(time.time_since_epoch()).count();
  std::time_t seconds = static_cast<std::time_t>(micros / 1000000);
  long long fraction = micros % 1000000;
  if (fraction < 0) {
    fraction += 1000000;
    --seconds;
  }
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[40];
  const int n =
      std::snprintf(text, sizeof(text), "%04d-%02d-%02dT%02d:%02d:%02d.%06lldZ", utc.tm_year + 1900,
                    utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec, fraction);
  dest.append(text, text + n);
}

void Append(spdlog::memory_buf_t& dest, const std::string& text) {
  dest.append(text.data(), text.data() + text.size());
}

const char* LevelName(spdlog::level::level_enum level) {
  const int i = static_cast<int>(level);
  return i >= 0 && i < 7 ? kLevelNames[i] : "info";
}

class LogFormatter : public spdlog::formatter {
 public:
  explicit LogFormatter(bool json) : json_(json) {}

  void format(const spdlog::details::log_msg& msg, spdlog::memory_buf_t& dest) override {
    const std::string payload(msg.payload.data(), msg.payload.size());
    if (!json_) {
      AppendUtcTime(msg.time, dest);
      Append(dest, absl::StrCat(" ", LevelName(msg.level), " ", payload, "\n"));
      return;
    }
    Append(dest, "{\"time\":\"");
    AppendUtcTime(msg.time, dest);
    Append(dest, absl::StrCat("\",\"level\":\"", LevelName(msg.level), "\","));
    if (!payload.empty() && payload[0] == kJsonEventMarker) {
      Append(dest, payload.substr(1));
    } else {
      Append(dest, absl::StrCat("\"event\":\"log\",\"message\":", JsonString(payload)));
    }
    Append(dest, "}\n");
  }

  std::unique_ptr<spdlog::formatter> clone() const override {
    return std::make_unique<LogFormatter>(json_);
  }

 private:
  const bool json_;
};

// gRPC's own log lines (gpr_log) as events of the same log, so that a
// JSON log stays all JSON.
void LogGrpcLine(gpr_log_func_args* args) {
  const spdlog::level::level_enum level =
      args->severity == GPR_LOG_SEVERITY_ERROR  ? spdlog::level::err
      : args->severity == GPR_LOG_SEVERITY_INFO ? spdlog::level::info
                                                : spdlog::level::debug;
  if (!spdlog::should_log(level)) return;
  spdlog::log(level, "{}",
              LogEvent("grpc.log")
                  .With("file", args->file != nullptr ? args->file : "")
                  .With("line", static_cast<std::int64_t>(args->line))
                  .With("message", args->message != nullptr ? args->message : "")
                  .line());
}

}  // namespace

absl::StatusOr<spdlog::level::level_enum> ParseLogLevel(const std::string& name) {
  const std::string lower = absl::AsciiStrToLower(name);
  for (int i = 0; i < 7; ++i) {
    if (lower == kLevelNames[i]) return static_cast<spdlog::level::level_enum>(i);
  }
  return absl::InvalidArgumentError(absl::StrCat(
      "log-level \"", name, "\" is not one of trace, debug, info, warn, error, critical, off"));
}

std::unique_ptr<spdlog::formatter> MakeLogFormatter(bool json) {
  return std::make_unique<LogFormatter>(json);
}

absl::Status ConfigureLogging(const std::string& level, const std::string& format) {
  absl::StatusOr<spdlog::level::level_enum> parsed = ParseLogLevel(level);
  if (!parsed.ok()) return parsed.status();
  const std::string lower_format = absl::AsciiStrToLower(format);
  if (lower_format != "text" && lower_format != "json") {
    return absl::InvalidArgumentError(
        absl::StrCat("log-format \"", format, "\" is not one of text, json"));
  }
  const bool json = lower_format == "json";
  auto logger = std::make_shared<spdlog::logger>("gyrocomp-server",
                                                 std::make_shared<spdlog::sinks::stderr_sink_mt>());
  logger->set_formatter(MakeLogFormatter(json));
  logger->set_level(*parsed);
  logger->flush_on(spdlog::level::trace);
  SetLogEventFormat(json ? LogEventFormat::kJson : LogEventFormat::kText);
  spdlog::set_default_logger(std::move(logger));
  spdlog::set_level(*parsed);
  gpr_set_log_function(LogGrpcLine);
  return absl::OkStatus();
}

}  // namespace gyrocomp
