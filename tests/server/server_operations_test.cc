// What an operator sees of the real gyrocomp-server binary: --version, the
// log level in any case (from a flag or GYROCOMP_LOG_LEVEL) and an unknown
// one refused, text and JSON logs on stderr (nothing on stdout), the
// documented exit codes, draining on SIGTERM (health NOT_SERVING while the
// listener still answers), and health following an SQLite registry that
// becomes unwritable and writable again.

#include <gmock/gmock.h>
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "absl/strings/str_split.h"
#include "grpc/health/v1/health.grpc.pb.h"
#include "nlohmann/json.hpp"
#include "server/rpc/server_exit_codes.h"
#include "tests/server/test_server.h"
#include "tests/testutil/server_process.h"
#include "version/version.h"

namespace gyrocomp::testing {
namespace {

using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::Not;
using ::testing::StartsWith;

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// gyrocomp-server (or another program) as a child with its stdout and stderr
// in separate files and `env` added to the environment.
class Child {
 public:
  // With `uid` >= 0 the child runs as that user (REQUIRES: root).
  Child(const TempDir& dir, const std::string& tag, std::vector<std::string> args,
        const std::vector<std::string>& env = {}, int uid = -1)
      : out_(dir.File(tag + ".stdout")), err_(dir.File(tag + ".stderr")) {
    std::vector<std::string> environment = env;
    for (char** e = environ; *e != nullptr; ++e) environment.emplace_back(*e);
    pid_ = fork();
    if (pid_ == 0) {
      std::freopen(out_.c_str(), "w", stdout);
      std::freopen(err_.c_str(), "w", stderr);
      if (uid >= 0 &&
          (setgid(static_cast<gid_t>(uid)) != 0 || setuid(static_cast<uid_t>(uid)) != 0)) {
        _exit(126);
      }
      std::vector<char*> argv, envp;
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      for (std::string& e : environment) envp.push_back(e.data());
      envp.push_back(nullptr);
      execve(argv[0], argv.data(), envp.data());
      _exit(127);
    }
  }
  ~Child() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      Wait();
    }
  }
  // Waits for the exit; its code, or -1 after a signal.
  int Wait() {
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  bool Signal(int sig) const { return pid_ > 0 && kill(pid_, sig) == 0; }
  std::string out() const { return ReadAll(out_); }
  std::string err() const { return ReadAll(err_); }

 private:
  std::string out_, err_;
  pid_t pid_ = -1;
};

std::string CliBinary() {
  const char* build = std::getenv("GYROCOMP_BUILD_DIR");
  return std::string(build != nullptr ? build : ".") + "/client/gyrocomp";
}

// Standard arguments: loopback, any port, a registry in `dir`.
std::vector<std::string> ServerArgs(const TempDir& dir, std::vector<std::string> extra) {
  std::vector<std::string> args = {
      ServerBinary(),          "--listen",    "127.0.0.1:0",   "--registry",
      dir.File("registry.db"), "--port-file", dir.File("port")};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

// The port from dir/port once the server listens (bounded wait), else 0.
int WaitForPort(const TempDir& dir) {
  for (int i = 0; i < 300; ++i) {
    std::ifstream in(dir.File("port"));
    int port = 0;
    if (in >> port && port > 0) return port;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return 0;
}

grpc::health::v1::HealthCheckResponse::ServingStatus Health(int port, grpc::Status* status) {
  auto stub = grpc::health::v1::Health::NewStub(
      grpc::CreateChannel("127.0.0.1:" + std::to_string(port), grpc::InsecureChannelCredentials()));
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
  grpc::health::v1::HealthCheckRequest request;
  grpc::health::v1::HealthCheckResponse response;
  *status = stub->Check(&context, request, &response);
  return response.status();
}

TEST(ServerOperationsTest, VersionIsTheProjectVersionInBothPrograms) {
  TempDir dir;
  Child server(dir, "server", {ServerBinary(), "--version"});
  EXPECT_EQ(server.Wait(), 0);
  EXPECT_EQ(server.out(), VersionLine("gyrocomp-server") + "\n");
  Child cli(dir, "cli", {CliBinary(), "--version"});
  EXPECT_EQ(cli.Wait(), 0);
  EXPECT_EQ(cli.out(), VersionLine("gyrocomp") + "\n");
  EXPECT_THAT(VersionLine("gyrocomp"), HasSubstr(ProjectVersion()));
  EXPECT_THAT(VersionLine("gyrocomp"), HasSubstr(GitRevision()));
}

TEST(ServerOperationsTest, LogLevelInCapitalsFromTheEnvironmentLogsAtThatLevel) {
  TempDir dir;
  Child server(dir, "server", ServerArgs(dir, {}), {"GYROCOMP_LOG_LEVEL=INFO"});
  ASSERT_GT(WaitForPort(dir), 0) << server.err();
  ASSERT_TRUE(server.Signal(SIGTERM));
  EXPECT_EQ(server.Wait(), kServerExitOk);
  const std::string err = server.err();
  // Logging is on (spdlog's from_str would have turned it off), in UTC,
  // on stderr; nothing goes to stdout.
  EXPECT_THAT(err, HasSubstr(" info event=server.listening "));
  EXPECT_THAT(err, HasSubstr(" info event=server.signal signal=SIGTERM"));
  EXPECT_THAT(err, HasSubstr(" info event=server.stopped"));
  const std::vector<std::string> lines = absl::StrSplit(err, '\n', absl::SkipEmpty());
  for (const std::string& line : lines) {
    EXPECT_THAT(line, ::testing::MatchesRegex(
                          "[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9]{2}:[0-9]{2}:[0-9]{2}\\.[0-9]{6}Z "
                          "(trace|debug|info|warn|error|critical) .*"));
  }
  EXPECT_THAT(server.out(), IsEmpty());
}

TEST(ServerOperationsTest, WarnLevelHidesInfo) {
  TempDir dir;
  Child server(dir, "server", ServerArgs(dir, {"--log-level", "Warn"}));
  ASSERT_GT(WaitForPort(dir), 0) << server.err();
  ASSERT_TRUE(server.Signal(SIGTERM));
  EXPECT_EQ(server.Wait(), kServerExitOk);
  EXPECT_THAT(server.err(), Not(HasSubstr("event=server.listening")));
}

TEST(ServerOperationsTest, UnknownLogLevelIsAConfigErrorNamingTheValidOnes) {
  TempDir dir;
  Child flag(dir, "flag", ServerArgs(dir, {"--log-level", "loud"}));
  EXPECT_EQ(flag.Wait(), kServerExitConfig);
  EXPECT_THAT(flag.err(), HasSubstr("loud"));
  EXPECT_THAT(flag.err(), HasSubstr("trace"));
  EXPECT_THAT(flag.err(), HasSubstr("critical"));
  Child env(dir, "env", ServerArgs(dir, {}), {"GYROCOMP_LOG_LEVEL=verbose"});
  EXPECT_EQ(env.Wait(), kServerExitConfig);
  EXPECT_THAT(env.err(), HasSubstr("verbose"));
}

TEST(ServerOperationsTest, JsonLogsAreOneObjectALineWithTimeLevelEventAndFields) {
  TempDir dir;
  Child server(dir, "server", ServerArgs(dir, {"--log-format", "json", "--log-level", "debug"}));
  const int port = WaitForPort(dir);
  ASSERT_GT(port, 0) << server.err();
  grpc::Status status;
  EXPECT_EQ(Health(port, &status), grpc::health::v1::HealthCheckResponse::SERVING);
  ASSERT_TRUE(server.Signal(SIGTERM));
  EXPECT_EQ(server.Wait(), kServerExitOk);
  EXPECT_THAT(server.out(), IsEmpty());
  int objects = 0;
  bool listening = false, rpc_end = false;
  const std::vector<std::string> lines = absl::StrSplit(server.err(), '\n', absl::SkipEmpty());
  for (const std::string& line : lines) {
    ++objects;
    const nlohmann::json object = nlohmann::json::parse(line, nullptr, false);
    ASSERT_TRUE(object.is_object()) << "not a JSON object: " << line;
    ASSERT_TRUE(object["time"].is_string()) << line;
    EXPECT_THAT(object["time"].get<std::string>(),
                ::testing::MatchesRegex("[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9]{2}:[0-9]{2}:[0-9]{2}"
                                        "\\.[0-9]{6}Z"));
    EXPECT_TRUE(object["level"].is_string()) << line;
    ASSERT_TRUE(object["event"].is_string()) << line;
    if (object["event"] == "server.listening") {
      listening = true;
      EXPECT_EQ(object["port"], port) << "a number, not a string: " << line;
      EXPECT_EQ(object["level"], "info");
      EXPECT_EQ(object["transport"], "plaintext");
    }
    if (object["event"] == "rpc.end" && object["method"] == "/grpc.health.v1.Health/Check") {
      rpc_end = true;
      EXPECT_EQ(object["code"], "OK");
      EXPECT_TRUE(object["duration_s"].is_number()) << line;
    }
  }
  EXPECT_GT(objects, 2);
  EXPECT_TRUE(listening) << server.err();
  EXPECT_TRUE(rpc_end) << server.err();
}

TEST(ServerOperationsTest, ExitCodes) {
  TempDir dir;
  // A bad value and an unknown flag: configuration.
  Child zero(dir, "zero", ServerArgs(dir, {"--training-threads", "0"}));
  EXPECT_EQ(zero.Wait(), kServerExitConfig);
  EXPECT_THAT(zero.err(), HasSubstr("training-threads"));
  Child unknown(dir, "unknown", ServerArgs(dir, {"--no-such-flag"}));
  EXPECT_EQ(unknown.Wait(), kServerExitConfig);
  // Not loopback and no tokens file: configuration.
  Child open(dir, "open",
             {ServerBinary(), "--listen", "0.0.0.0:0", "--registry", dir.File("registry.db")});
  EXPECT_EQ(open.Wait(), kServerExitConfig);

  // A port another socket holds: cannot bind.
  const int holder = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof(addr);
  ASSERT_EQ(bind(holder, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)), 0);
  ASSERT_EQ(listen(holder, 1), 0);
  ASSERT_EQ(getsockname(holder, reinterpret_cast<sockaddr*>(&addr), &len), 0);
  const std::string taken = "127.0.0.1:" + std::to_string(ntohs(addr.sin_port));
  Child busy(dir, "busy",
             {ServerBinary(), "--listen", taken, "--registry", dir.File("registry.db")});
  EXPECT_EQ(busy.Wait(), kServerExitListen) << busy.err();
  EXPECT_THAT(busy.err(), HasSubstr("event=server.start_failed"));
  // The port nobody listens on any more: a PostgreSQL registry there cannot
  // be reached.
  close(holder);
  Child registry(dir, "registry",
                 {ServerBinary(), "--listen", "127.0.0.1:0", "--registry",
                  "postgresql://gyrocomp@" + taken + "/gyrocomp?connect_timeout=2"});
  EXPECT_EQ(registry.Wait(), kServerExitRegistry) << registry.err();
}

TEST(ServerOperationsTest, SigtermDrainsWithHealthNotServingWhileStillListening) {
  TempDir dir;
  Child server(dir, "server", ServerArgs(dir, {"--drain-s", "3", "--log-level", "info"}));
  const int port = WaitForPort(dir);
  ASSERT_GT(port, 0) << server.err();
  grpc::Status status;
  ASSERT_EQ(Health(port, &status), grpc::health::v1::HealthCheckResponse::SERVING);
  ASSERT_TRUE(server.Signal(SIGTERM));
  // Within the drain the listener still answers, and says NOT_SERVING.
  bool not_serving = false;
  for (int i = 0; i < 100 && !not_serving; ++i) {
    const auto serving = Health(port, &status);
    if (!status.ok()) break;  // the drain is over
    not_serving = serving == grpc::health::v1::HealthCheckResponse::NOT_SERVING;
    if (!not_serving) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_TRUE(not_serving) << server.err();
  EXPECT_EQ(server.Wait(), kServerExitOk);
  const std::string err = server.err();
  EXPECT_THAT(err, HasSubstr("event=health.changed status=NOT_SERVING"));
  EXPECT_LT(err.find("event=server.draining"), err.find("event=server.shutting_down")) << err;
}

// Root may write anything, so the server then runs as "nobody" on a
// registry directory it owns; otherwise as this user.
TEST(ServerOperationsTest, HealthFollowsAnSqliteRegistryThatBecomesUnwritable) {
  TempDir dir;
  const std::string registry_dir = dir.File("registry");
  std::filesystem::create_directory(registry_dir);
  const int uid = getuid() == 0 ? 65534 : -1;
  if (uid >= 0) {
    std::filesystem::permissions(dir.path(), std::filesystem::perms::owner_all |
                                                 std::filesystem::perms::group_exec |
                                                 std::filesystem::perms::others_exec);
    ASSERT_EQ(chown(registry_dir.c_str(), 65534, 65534), 0);
    ASSERT_EQ(chown(dir.path().c_str(), 0, 0), 0);
  }
  const std::string port_dir = uid >= 0 ? registry_dir : dir.path();
  Child server(dir, "server",
               {ServerBinary(), "--listen", "127.0.0.1:0", "--registry",
                registry_dir + "/registry.db", "--port-file", port_dir + "/port",
                "--health-check-interval-s", "0.2", "--log-level", "info"},
               {}, uid);
  int port = 0;
  for (int i = 0; i < 300 && port == 0; ++i) {
    std::ifstream in(port_dir + "/port");
    if (!(in >> port)) port = 0;
    if (port == 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_GT(port, 0) << server.err();
  // Polls (bounded: 30 s, far above the 0.2 s period) for `want`.
  auto wait_for = [port](grpc::health::v1::HealthCheckResponse::ServingStatus want) {
    for (int i = 0; i < 300; ++i) {
      grpc::Status status;
      if (Health(port, &status) == want && status.ok()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return false;
  };
  EXPECT_TRUE(wait_for(grpc::health::v1::HealthCheckResponse::SERVING)) << server.err();
  std::filesystem::permissions(
      registry_dir, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
  EXPECT_TRUE(wait_for(grpc::health::v1::HealthCheckResponse::NOT_SERVING)) << server.err();
  std::filesystem::permissions(registry_dir, std::filesystem::perms::owner_all);
  EXPECT_TRUE(wait_for(grpc::health::v1::HealthCheckResponse::SERVING)) << server.err();
  ASSERT_TRUE(server.Signal(SIGTERM));
  EXPECT_EQ(server.Wait(), kServerExitOk);
  EXPECT_THAT(server.err(), HasSubstr("event=health.changed status=NOT_SERVING reason="));
  EXPECT_THAT(server.err(), HasSubstr("is not writable"));
}

}  // namespace
}  // namespace gyrocomp::testing
