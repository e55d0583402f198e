#ifndef GYROCOMP_TESTS_CLIENT_REMOTE_SERVER_PROCESS_H_
#define GYROCOMP_TESTS_CLIENT_REMOTE_SERVER_PROCESS_H_

// A real gyrocomp-server started as a subprocess on 127.0.0.1 with a temp
// registry, for the client's end-to-end tests.

#include <sys/types.h>

#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "tests/testutil/temp_dir.h"

namespace gyrocomp::testing {

// A port on 127.0.0.1 nobody listens on right now (bound, read, closed).
int UnusedLoopbackPort();

// Path of the gyrocomp-server binary under test (GYROCOMP_SERVER_PATH).
std::string ServerBinary();
// Path of the gyrocomp CLI under test (GYROCOMP_CLI_PATH).
std::string CliBinary();

class ServerProcess {
 public:
  struct Options {
    std::string host = "127.0.0.1";  // a loopback address to listen on
    int port = 0;                    // 0: any free port (read from --port-file)
    std::string registry_path;       // empty: <dir>/registry.db
    std::string tokens_text;         // non-empty: written to a tokens file
    std::vector<std::string> extra_args;
  };

  // Starts the server and waits (up to 60 s) until it listens.
  // UNAVAILABLE with its stderr when it exits or does not come up.
  static absl::StatusOr<std::unique_ptr<ServerProcess>> Start(const Options& options);
  static absl::StatusOr<std::unique_ptr<ServerProcess>> Start() { return Start(Options{}); }
  ~ServerProcess();  // SIGTERM, then waits

  int port() const { return port_; }
  std::string address() const { return host_ + ":" + std::to_string(port_); }
  const std::string& registry_path() const { return registry_path_; }
  // Stops the server now (SIGKILL when `hard`) and waits for it.
  void Stop(bool hard = false);

 private:
  ServerProcess() = default;

  TempDir dir_;
  pid_t pid_ = -1;
  std::string host_;
  int port_ = 0;
  std::string registry_path_;
};

}  // namespace gyrocomp::testing

#endif  // GYROCOMP_TESTS_CLIENT_REMOTE_SERVER_PROCESS_H_
