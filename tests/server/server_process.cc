#include "tests/server/server_process.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <thread>

namespace gyrocomp::testing {

std::string ServerBinary() {
  const char* build = std::getenv("GYROCOMP_BUILD_DIR");
  return std::string(build != nullptr ? build : ".") + "/server/gyrocomp-server";
}

ServerProcess::ServerProcess(const TempDir& dir, const std::string& tag,
                             const std::vector<std::string>& extra_args, std::string registry) {
  port_file_ = dir.File("port-" + tag);
  log_ = dir.File("server-" + tag + ".log");
  if (registry.empty()) registry = dir.File("registry.db");
  std::vector<std::string> args = {
      ServerBinary(), "--listen", "127.0.0.1:0",        "--registry", registry,
      "--port-file",  port_file_, "--shutdown-grace-s", "2"};
  // Quiet unless the caller asks for another level.
  if (std::find(extra_args.begin(), extra_args.end(), "--log-level") == extra_args.end()) {
    args.insert(args.end(), {"--log-level", "warn"});
  }
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  pid_ = fork();
  if (pid_ == 0) {
    std::freopen(log_.c_str(), "w", stderr);
    std::freopen(log_.c_str(), "a", stdout);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  // Wait (bounded) for the port file.
  for (int i = 0; i < 300 && port_ == 0; ++i) {
    std::ifstream in(port_file_);
    if (!(in >> port_)) port_ = 0;
    if (port_ == 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      break;
    }
  }
}

ServerProcess::~ServerProcess() {
  if (pid_ > 0) Kill(SIGKILL);
}

int ServerProcess::Kill(int sig) {
  kill(pid_, sig);
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = -1;
  return status;
}

std::shared_ptr<grpc::Channel> ServerProcess::Channel() const {
  return grpc::CreateChannel("127.0.0.1:" + std::to_string(port_),
                             grpc::InsecureChannelCredentials());
}

}  // namespace gyrocomp::testing
