// The real gyrocomp-server binary as a subprocess: kill -9 while it trains,
// start it again on the same registry; and a graceful SIGTERM.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "core/model/model_codec.h"
#include "registry/sqlite_registry.h"
#include "tests/server/test_server.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::testing {
namespace {

std::string ServerBinary() {
  const char* build = std::getenv("GYROCOMP_BUILD_DIR");
  return std::string(build != nullptr ? build : ".") + "/server/gyrocomp-server";
}

// A gyrocomp-server child process on a free loopback port.
class ServerProcess {
 public:
  ServerProcess(const TempDir& dir, const std::string& tag) {
    port_file_ = dir.File("port-" + tag);
    const std::string log = dir.File("server-" + tag + ".log");
    std::vector<std::string> args = {ServerBinary(), "--listen", "127.0.0.1:0",
                                     "--registry", dir.File("registry.db"),
                                     "--port-file", port_file_,
                                     "--log-level", "warn",
                                     "--shutdown-grace-s", "2"};
    pid_ = fork();
    if (pid_ == 0) {
      std::freopen(log.c_str(), "w", stderr);
      std::freopen(log.c_str(), "a", stdout);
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
  ~ServerProcess() {
    if (pid_ > 0) Kill(SIGKILL);
  }
  bool running() const { return pid_ > 0 && port_ > 0; }
  // Sends `sig` and waits for the process; returns its wait status.
  int Kill(int sig) {
    kill(pid_, sig);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return status;
  }
  std::shared_ptr<grpc::Channel> Channel() const {
    return grpc::CreateChannel("127.0.0.1:" + std::to_string(port_),
                               grpc::InsecureChannelCredentials());
  }

 private:
  std::string port_file_;
  pid_t pid_ = -1;
  int port_ = 0;
};

TEST(RestartTest, KillNineWhileTrainingLeavesAConsistentRegistry) {
  TempDir dir;
  const std::string serial = "GYRO-CRASH";
  const std::vector<Record> data = SimRecords(serial, 2, 13);
  std::vector<std::string> fingerprints;
  {
    ServerProcess server(dir, "a");
    ASSERT_TRUE(server.running()) << "see " << dir.path();
    auto compensation = v1::Compensation::NewStub(server.Channel());
    for (int v = 1; v <= 2; ++v) {
      v1::TrainSpec spec = LinearSpec(serial);
      (*spec.mutable_recipe_options())["seed"] = std::to_string(v);
      TrainCall call = Train(*compensation, spec, ToBatches(data, 300));
      ASSERT_TRUE(call.status.ok()) << call.status.error_message();
      EXPECT_EQ(call.result.version(), v);
      fingerprints.push_back(call.result.data_fingerprint());
    }
    // A long training; kill -9 once it is training.
    grpc::ClientContext context;
    auto stream = compensation->Train(&context);
    v1::TrainRequest request;
    *request.mutable_spec() = SlowSpec(serial);
    request.mutable_spec()->set_set_alias("candidate");
    ASSERT_TRUE(stream->Write(request));
    for (const v1::SampleBatch& b : ToBatches(data, 300)) {
      *request.mutable_batch() = b;
      ASSERT_TRUE(stream->Write(request));
    }
    ASSERT_TRUE(stream->WritesDone());
    v1::TrainResponse response;
    bool training = false;
    while (!training && stream->Read(&response)) {
      training = response.progress().phase() == "train" && response.progress().epoch() > 0;
    }
    ASSERT_TRUE(training);
    const int status = server.Kill(SIGKILL);
    EXPECT_TRUE(WIFSIGNALED(status));
    while (stream->Read(&response)) {
    }
    EXPECT_EQ(stream->Finish().error_code(), grpc::StatusCode::UNAVAILABLE);
  }

  ServerProcess restarted(dir, "b");
  ASSERT_TRUE(restarted.running()) << "see " << dir.path();
  {
    // The store is intact and holds exactly the two finished versions.
    GYRO_ASSERT_OK_AND_ASSIGN(std::unique_ptr<ModelRegistry> registry,
                              OpenSqliteRegistry(dir.File("registry.db")));
    EXPECT_TRUE(registry->CheckIntegrity().ok());
    GYRO_ASSERT_OK_AND_ASSIGN(Page<ModelVersionInfo> models, registry->ListModels(serial, {}));
    ASSERT_EQ(models.items.size(), 2u);
    EXPECT_EQ(models.items[0].version, 2);
    EXPECT_EQ(models.items[1].version, 1);
    EXPECT_EQ(registry->Resolve(serial, "candidate").status().code(), absl::StatusCode::kNotFound);
    for (std::int64_t v : {1, 2}) {
      GYRO_ASSERT_OK_AND_ASSIGN(StoredModel stored, registry->GetVersion(serial, v, true));
      EXPECT_EQ(stored.info.data_fingerprint, fingerprints[static_cast<std::size_t>(v - 1)]);
      absl::StatusOr<Model> model = DecodeModel(stored.model_bytes);
      EXPECT_TRUE(model.ok()) << model.status();
    }
  }
  // Every earlier version loads and serves in the restarted server, and the
  // next training gets version 3.
  auto compensation = v1::Compensation::NewStub(restarted.Channel());
  for (std::int64_t v : {1, 2}) {
    CompensateCall call =
        Compensate(*compensation, CompensateRequests(Header(serial, v), ToBatches(data, 300)));
    ASSERT_TRUE(call.status.ok()) << call.status.error_message();
    EXPECT_EQ(call.opened.version(), v);
  }
  TrainCall next = Train(*compensation, LinearSpec(serial), ToBatches(data, 300));
  ASSERT_TRUE(next.status.ok()) << next.status.error_message();
  EXPECT_EQ(next.result.version(), 3);
}

TEST(RestartTest, SigtermShutsDownCleanly) {
  TempDir dir;
  ServerProcess server(dir, "t");
  ASSERT_TRUE(server.running());
  auto compensation = v1::Compensation::NewStub(server.Channel());
  ASSERT_TRUE(Train(*compensation, LinearSpec("GYRO-TERM"),
                    ToBatches(SimRecords("GYRO-TERM", 2, 1), 600))
                  .status.ok());
  const int status = server.Kill(SIGTERM);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  GYRO_ASSERT_OK_AND_ASSIGN(std::unique_ptr<ModelRegistry> registry,
                            OpenSqliteRegistry(dir.File("registry.db")));
  EXPECT_TRUE(registry->CheckIntegrity().ok());
  EXPECT_TRUE(registry->GetVersion("GYRO-TERM", 1, false).ok());
}

}  // namespace
}  // namespace gyrocomp::testing
