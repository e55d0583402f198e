#include "tests/client/remote/server_process.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "core/base/file_io.h"

namespace gyrocomp::testing {
namespace {

std::string ReadAll(const std::string& path) { return ReadFile(path).value_or(""); }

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
  const char* env = std::getenv("GYROCOMP_SERVER_PATH");
  return env != nullptr ? env : "";
#endif
}

std::string CliBinary() {
#ifdef GYROCOMP_CLI_PATH
  return GYROCOMP_CLI_PATH;
#else
  const char* env = std::getenv("GYROCOMP_CLI_PATH");
  return env != nullptr ? env : "";
#endif
}

absl::StatusOr<std::unique_ptr<ServerProcess>> ServerProcess::Start(const Options& options) {
  std::unique_ptr<ServerProcess> p(new ServerProcess());
  p->host_ = options.host;
  p->registry_path_ =
      options.registry_path.empty() ? p->dir_.File("registry.db") : options.registry_path;
  const std::string port_file = p->dir_.File("port");
  const std::string log_file = p->dir_.File("server.log");
  std::vector<std::string> args = {ServerBinary(),
                                   "--listen",
                                   absl::StrCat(options.host, ":", options.port),
                                   "--registry",
                                   p->registry_path_,
                                   "--port-file",
                                   port_file,
                                   "--log-level",
                                   "error",
                                   "--shutdown-grace-s",
                                   "1"};
  if (!options.tokens_text.empty()) {
    const std::string tokens = p->dir_.File("tokens");
    { std::ofstream(tokens) << options.tokens_text; }
    // The server refuses a tokens file others may read.
    std::filesystem::permissions(
        tokens, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
    args.push_back("--tokens");
    args.push_back(tokens);
  }
  args.insert(args.end(), options.extra_args.begin(), options.extra_args.end());

  const pid_t pid = fork();
  if (pid < 0) return absl::InternalError("fork failed");
  if (pid == 0) {
    std::freopen(log_file.c_str(), "w", stderr);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  p->pid_ = pid;
  const absl::Time give_up = absl::Now() + absl::Seconds(60);
  while (absl::Now() < give_up) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) {
      p->pid_ = -1;
      return absl::UnavailableError(
          absl::StrCat("gyrocomp-server exited during start-up: ", ReadAll(log_file)));
    }
    const std::string port = ReadAll(port_file);
    if (!port.empty()) {
      p->port_ = std::atoi(port.c_str());
      return p;
    }
    absl::SleepFor(absl::Milliseconds(20));
  }
  return absl::UnavailableError(
      absl::StrCat("gyrocomp-server did not come up: ", ReadAll(log_file)));
}

void ServerProcess::Stop(bool hard) {
  if (pid_ <= 0) return;
  kill(pid_, hard ? SIGKILL : SIGTERM);
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = -1;
}

ServerProcess::~ServerProcess() { Stop(); }

}  // namespace gyrocomp::testing
