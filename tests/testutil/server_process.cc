#include "tests/testutil/server_process.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "core/base/file_io.h"

namespace gyrocomp::testing {
namespace {

std::string ReadAll(const std::string& path) { return ReadFile(path).value_or(""); }

ServerProcess::Options ConstructorOptions(const TempDir& dir, const std::string& tag,
                                          const std::vector<std::string>& extra_args,
                                          std::string registry) {
  ServerProcess::Options o;
  o.dir = dir.path();
  o.tag = tag;
  o.registry_path = std::move(registry);
  o.log_level = "warn";
  o.shutdown_grace_s = 2;
  o.stop_signal = SIGKILL;
  o.extra_args = extra_args;
  return o;
}

}  // namespace

int UnusedLoopbackPort() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  socklen_t len = sizeof(addr);
  if (fd < 0 || bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 ||
      getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
    if (fd >= 0) close(fd);
    throw std::runtime_error("cannot pick a loopback port");
  }
  const int port = ntohs(addr.sin_port);
  close(fd);
  return port;
}

std::string ServerBinary() {
#ifdef GYROCOMP_SERVER_PATH
  return GYROCOMP_SERVER_PATH;
#else
  const char* build = std::getenv("GYROCOMP_BUILD_DIR");
  return std::string(build != nullptr ? build : ".") + "/server/gyrocomp-server";
#endif
}

absl::StatusOr<std::unique_ptr<ServerProcess>> ServerProcess::Start(const Options& options) {
  std::unique_ptr<ServerProcess> p(new ServerProcess(options));
  if (absl::Status s = p->Launch(); !s.ok()) return s;
  return p;
}

ServerProcess::ServerProcess(const TempDir& dir, const std::string& tag,
                             const std::vector<std::string>& extra_args, std::string registry)
    : ServerProcess(ConstructorOptions(dir, tag, extra_args, std::move(registry))) {
  Launch().IgnoreError();
}

ServerProcess::ServerProcess(const Options& options) : options_(options) {
  if (options_.dir.empty()) {
    own_dir_.emplace();
    options_.dir = own_dir_->path();
  }
  const std::string suffix = options_.tag.empty() ? "" : "-" + options_.tag;
  port_file_ = options_.dir + "/port" + suffix;
  log_ = options_.dir + "/server" + suffix + ".log";
  if (options_.registry_path.empty()) options_.registry_path = options_.dir + "/registry.db";
}

absl::Status ServerProcess::Launch() {
  const Options& o = options_;
  std::vector<std::string> args = {
      ServerBinary(), "--listen",           absl::StrCat(o.host, ":", o.port),
      "--registry",   o.registry_path,      "--port-file",
      port_file_,     "--shutdown-grace-s", absl::StrCat(o.shutdown_grace_s)};
  if (std::find(o.extra_args.begin(), o.extra_args.end(), "--log-level") == o.extra_args.end()) {
    args.insert(args.end(), {"--log-level", o.log_level});
  }
  if (!o.tokens_text.empty()) {
    const std::string tokens = o.dir + "/tokens" + (o.tag.empty() ? "" : "-" + o.tag);
    { std::ofstream(tokens) << o.tokens_text; }
    // The server refuses a tokens file others may read.
    std::filesystem::permissions(
        tokens, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
    args.insert(args.end(), {"--tokens", tokens});
  }
  args.insert(args.end(), o.extra_args.begin(), o.extra_args.end());

  const pid_t pid = fork();
  if (pid < 0) return absl::InternalError("fork failed");
  if (pid == 0) {
    std::freopen(log_.c_str(), "w", stderr);
    std::freopen(log_.c_str(), "a", stdout);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  pid_ = pid;
  const absl::Time give_up = absl::Now() + absl::Seconds(60);
  while (absl::Now() < give_up) {
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      return absl::UnavailableError(
          absl::StrCat("gyrocomp-server exited during start-up: ", ReadAll(log_)));
    }
    const std::string port = ReadAll(port_file_);
    if (!port.empty()) {
      port_ = std::atoi(port.c_str());
      if (port_ > 0) return absl::OkStatus();
    }
    absl::SleepFor(absl::Milliseconds(20));
  }
  return absl::UnavailableError(absl::StrCat("gyrocomp-server did not come up: ", ReadAll(log_)));
}

ServerProcess::~ServerProcess() {
  if (pid_ > 0) Kill(options_.stop_signal);
}

int ServerProcess::Kill(int sig) {
  if (pid_ <= 0) return 0;
  kill(pid_, sig);
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = -1;
  return status;
}

void ServerProcess::Stop(bool hard) { Kill(hard ? SIGKILL : SIGTERM); }

std::shared_ptr<grpc::Channel> ServerProcess::Channel() const {
  return grpc::CreateChannel(address(), grpc::InsecureChannelCredentials());
}

}  // namespace gyrocomp::testing
