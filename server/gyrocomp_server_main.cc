// gyrocomp-server: see server/README.md (exit codes:
// server/rpc/server_exit_codes.h).

#include <signal.h>

#include <chrono>
#include <iostream>
#include <string>

#include "absl/status/status.h"
#include "core/base/file_io.h"
#include "core/base/stop_signals.h"
#include "server/http/console_http_server.h"
#include "server/rpc/event_log.h"
#include "server/rpc/gyrocomp_server.h"
#include "server/rpc/log_setup.h"
#include "server/rpc/server_exit_codes.h"
#include "server/rpc/server_options.h"
#include "spdlog/spdlog.h"

namespace {

// Writes `port` to `path` (no-op for an empty path) with
// WriteFileAtomically, so a reader never sees a half-written one.
bool WritePortFile(const std::string& path, int port) {
  if (path.empty()) return true;
  if (!gyrocomp::WriteFileAtomically(path, std::to_string(port) + "\n").ok()) {
    spdlog::critical("{}", gyrocomp::LogEvent("server.port_file_failed").With("file", path).line());
    return false;
  }
  return true;
}

std::chrono::milliseconds Milliseconds(double seconds) {
  return std::chrono::milliseconds(static_cast<long long>(seconds * 1000.0));
}

}  // namespace

int main(int argc, char** argv) {
  // Before any thread exists, so only the main thread takes them (below).
  gyrocomp::StopSignals stop;

  gyrocomp::ParsedCommandLine parsed = gyrocomp::ParseCommandLine(argc, argv);
  if (parsed.exit_now) return parsed.exit_code;
  const gyrocomp::ServerOptions& options = parsed.options;
  if (absl::Status s = gyrocomp::ConfigureLogging(options.log_level, options.log_format); !s.ok()) {
    std::cerr << "gyrocomp-server: " << s.message() << "\n";
    return gyrocomp::kServerExitConfig;
  }

  absl::StatusOr<std::unique_ptr<gyrocomp::GyrocompServer>> server =
      gyrocomp::GyrocompServer::Start(options);
  if (!server.ok()) {
    const gyrocomp::ServerExitCode code = gyrocomp::ServerExitCodeFor(server.status());
    spdlog::critical("{}", gyrocomp::LogEvent("server.start_failed")
                               .With("code", absl::StatusCodeToString(server.status().code()))
                               .With("message", std::string(server.status().message()))
                               .With("exit_code", static_cast<std::int64_t>(code))
                               .line());
    return code;
  }
  if (!WritePortFile(options.port_file, (*server)->port()) ||
      !WritePortFile(options.metrics_port_file, (*server)->metrics_port())) {
    return gyrocomp::kServerExitInternal;
  }
  std::unique_ptr<gyrocomp::ConsoleHttpServer> console;
  if (!options.http_listen.empty()) {
    absl::StatusOr<std::unique_ptr<gyrocomp::ConsoleHttpServer>> started =
        gyrocomp::ConsoleHttpServer::Start(options, **server);
    if (!started.ok()) {
      const gyrocomp::ServerExitCode code = gyrocomp::ServerExitCodeFor(started.status());
      spdlog::critical("{}", gyrocomp::LogEvent("console.start_failed")
                                 .With("code", absl::StatusCodeToString(started.status().code()))
                                 .With("message", std::string(started.status().message()))
                                 .With("exit_code", static_cast<std::int64_t>(code))
                                 .line());
      return code;
    }
    console = *std::move(started);
    if (!WritePortFile(options.http_port_file, console->port())) {
      return gyrocomp::kServerExitInternal;
    }
  }

  const int signal_number = stop.Wait();
  spdlog::info("{}", gyrocomp::LogEvent("server.signal")
                         .With("signal", signal_number == SIGINT ? "SIGINT" : "SIGTERM")
                         .line());
  (*server)->Drain(Milliseconds(options.drain_s));
  if (console != nullptr) console->Stop();  // it reads the engine
  (*server)->Shutdown(Milliseconds(options.shutdown_grace_s));
  server->reset();
  return gyrocomp::kServerExitOk;
}
