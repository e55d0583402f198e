#ifndef GYROCOMP_TESTS_SERVER_SERVER_PROCESS_H_
#define GYROCOMP_TESTS_SERVER_SERVER_PROCESS_H_

#include <grpcpp/grpcpp.h>
#include <sys/types.h>

#include <memory>
#include <string>
#include <vector>

#include "tests/server/test_server.h"

namespace gyrocomp::testing {

// $GYROCOMP_BUILD_DIR/server/gyrocomp-server.
std::string ServerBinary();

// The real gyrocomp-server binary as a child process on a free loopback
// port, its log in dir/server-<tag>.log. The constructor waits (up to 15 s)
// for the port file; the destructor kills it with SIGKILL if it still runs.
class ServerProcess {
 public:
  // `registry` defaults to dir/registry.db; `extra_args` go after the
  // standard ones (--log-level warn unless they name another level).
  ServerProcess(const TempDir& dir, const std::string& tag,
                const std::vector<std::string>& extra_args = {}, std::string registry = "");
  ~ServerProcess();
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  bool running() const { return pid_ > 0 && port_ > 0; }
  int port() const { return port_; }
  pid_t pid() const { return pid_; }
  const std::string& log_path() const { return log_; }
  // Sends `sig` and waits for the process; returns its wait status.
  int Kill(int sig);
  std::shared_ptr<grpc::Channel> Channel() const;

 private:
  std::string port_file_;
  std::string log_;
  pid_t pid_ = -1;
  int port_ = 0;
};

}  // namespace gyrocomp::testing

#endif  // GYROCOMP_TESTS_SERVER_SERVER_PROCESS_H_
