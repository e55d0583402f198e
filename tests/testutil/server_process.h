#ifndef GYROCOMP_TESTS_TESTUTIL_SERVER_PROCESS_H_
#define GYROCOMP_TESTS_TESTUTIL_SERVER_PROCESS_H_

// The real gyrocomp-server binary as a child process on a loopback port, for
// the tests that need the program itself (restarts, signals, the client's and
// the fleet's end-to-end tests).

#include <grpcpp/grpcpp.h>
#include <signal.h>
#include <sys/types.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "tests/testutil/temp_dir.h"

namespace gyrocomp::testing {

// A port on 127.0.0.1 nobody listens on right now (bound, read, closed).
int UnusedLoopbackPort();

// Path of the gyrocomp-server binary under test: the build's target file
// (GYROCOMP_SERVER_PATH), else $GYROCOMP_BUILD_DIR/server/gyrocomp-server.
std::string ServerBinary();

// Not thread-safe; one test thread owns it.
class ServerProcess {
 public:
  struct Options {
    std::string host = "127.0.0.1";  // a loopback address to listen on
    int port = 0;                    // 0: any free port (read from --port-file)
    // Where the port file and the log go (and the registry by default);
    // empty: a temporary directory that lives as long as this object.
    std::string dir;
    // Names the files in `dir`: port-<tag> and server-<tag>.log; empty:
    // port and server.log.
    std::string tag;
    std::string registry_path;  // empty: <dir>/registry.db
    std::string tokens_text;    // non-empty: written to a 0600 tokens file
    // --log-level unless extra_args name one.
    std::string log_level = "error";
    // --shutdown-grace-s.
    int shutdown_grace_s = 1;
    // What the destructor sends to a server still running (and waits).
    int stop_signal = SIGTERM;
    std::vector<std::string> extra_args;  // after the standard ones
  };

  // Starts the server and waits (up to 60 s) until it listens.
  // UNAVAILABLE with its log when it exits or does not come up; INTERNAL
  // when it cannot fork.
  static absl::StatusOr<std::unique_ptr<ServerProcess>> Start(const Options& options);
  static absl::StatusOr<std::unique_ptr<ServerProcess>> Start() { return Start(Options{}); }

  // Starts a server with its files in `dir` (port-<tag>, server-<tag>.log),
  // --log-level warn unless `extra_args` name another, --shutdown-grace-s 2,
  // SIGKILL on destruction. `registry` defaults to dir/registry.db. Does not
  // fail: running() says whether it came up, log_path() why not.
  ServerProcess(const TempDir& dir, const std::string& tag,
                const std::vector<std::string>& extra_args = {}, std::string registry = "");
  ~ServerProcess();
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  bool running() const { return pid_ > 0 && port_ > 0; }
  int port() const { return port_; }
  pid_t pid() const { return pid_; }
  std::string address() const { return options_.host + ":" + std::to_string(port_); }
  const std::string& registry_path() const { return options_.registry_path; }
  const std::string& log_path() const { return log_; }
  std::shared_ptr<grpc::Channel> Channel() const;

  // Sends `sig` and waits for the process; returns its wait status (0 when
  // it had already gone).
  int Kill(int sig);
  // Stops the server now (SIGKILL when `hard`, else SIGTERM) and waits.
  void Stop(bool hard = false);

 private:
  // Names the files; options.dir and registry_path filled in.
  explicit ServerProcess(const Options& options);
  // Forks the server and waits for its port file. OK once it listens.
  absl::Status Launch();

  std::optional<TempDir> own_dir_;  // when Options::dir is empty
  Options options_;
  std::string port_file_;
  std::string log_;
  pid_t pid_ = -1;
  int port_ = 0;
};

}  // namespace gyrocomp::testing

#endif  // GYROCOMP_TESTS_TESTUTIL_SERVER_PROCESS_H_
