// gyrocomp-server: see server/README.md.

#include <pthread.h>
#include <signal.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "server/http/console_http_server.h"
#include "server/rpc/gyrocomp_server.h"
#include "server/rpc/server_options.h"
#include "spdlog/spdlog.h"

namespace {

// Writes `port` to `path` (no-op for an empty path); renames a temporary
// file into place so a reader never sees a half-written one.
bool WritePortFile(const std::string& path, int port) {
  if (path.empty()) return true;
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << port << "\n";
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    spdlog::critical("cannot write port file {}", path);
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  // Block SIGINT and SIGTERM before any thread exists, so every thread
  // inherits the mask and only the main thread takes them (sigwait below).
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  gyrocomp::ParsedCommandLine parsed = gyrocomp::ParseCommandLine(argc, argv);
  if (parsed.exit_now) return parsed.exit_code;
  const gyrocomp::ServerOptions& options = parsed.options;
  spdlog::set_level(spdlog::level::from_str(options.log_level));

  absl::StatusOr<std::unique_ptr<gyrocomp::GyrocompServer>> server =
      gyrocomp::GyrocompServer::Start(options);
  if (!server.ok()) {
    spdlog::critical("cannot start: {}", server.status().ToString());
    return 1;
  }
  if (!WritePortFile(options.port_file, (*server)->port()) ||
      !WritePortFile(options.metrics_port_file, (*server)->metrics_port())) {
    return 1;
  }
  std::unique_ptr<gyrocomp::ConsoleHttpServer> console;
  if (!options.http_listen.empty()) {
    absl::StatusOr<std::unique_ptr<gyrocomp::ConsoleHttpServer>> started =
        gyrocomp::ConsoleHttpServer::Start(options, **server);
    if (!started.ok()) {
      spdlog::critical("cannot start the console: {}", started.status().ToString());
      return 1;
    }
    console = *std::move(started);
    if (!WritePortFile(options.http_port_file, console->port())) return 1;
  }

  int signal_number = 0;
  sigwait(&signals, &signal_number);
  spdlog::info("signal {} received", signal_number == SIGINT ? "SIGINT" : "SIGTERM");
  if (console != nullptr) console->Stop();  // it reads the engine
  (*server)->Shutdown(
      std::chrono::milliseconds(static_cast<long long>(options.shutdown_grace_s * 1000.0)));
  server->reset();
  return 0;
}
