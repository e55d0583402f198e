// gyrocomp-server: see server/README.md.

#include <pthread.h>
#include <signal.h>

#include <chrono>
#include <cstdio>
#include <fstream>

#include "server/rpc/gyrocomp_server.h"
#include "server/rpc/server_options.h"
#include "spdlog/spdlog.h"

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
  if (!options.port_file.empty()) {
    const std::string tmp = options.port_file + ".tmp";
    {
      std::ofstream out(tmp);
      out << (*server)->port() << "\n";
    }
    // Rename so a reader never sees a half-written file.
    if (std::rename(tmp.c_str(), options.port_file.c_str()) != 0) {
      spdlog::critical("cannot write port file {}", options.port_file);
      return 1;
    }
  }

  int signal_number = 0;
  sigwait(&signals, &signal_number);
  spdlog::info("signal {} received", signal_number == SIGINT ? "SIGINT" : "SIGTERM");
  (*server)->Shutdown(std::chrono::milliseconds(
      static_cast<long long>(options.shutdown_grace_s * 1000.0)));
  server->reset();
  return 0;
}
