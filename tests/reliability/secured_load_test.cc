// gyrocomp-loadgen against a secured server: over mutual TLS with a bearer
// token (and refused in plaintext), with the server's log free of the
// token afterwards; and a load generator holding every stream its token
// may open, killed with SIGKILL, whose slots come back once its
// connections are gone while another client's stream goes on.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "tests/server/test_certificates.h"
#include "tests/server/test_server.h"
#include "tests/testutil/server_process.h"

namespace gyrocomp::testing {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

constexpr char kToken[] = "loadgen-admin-token-0123456789";
constexpr char kOtherToken[] = "other-station-token-0123456789";

std::string LoadgenBinary() {
  const char* build = std::getenv("GYROCOMP_BUILD_DIR");
  return std::string(build != nullptr ? build : ".") + "/bench/loadgen/gyrocomp-loadgen";
}

// gyrocomp-loadgen as a child process with `args`, the token in its
// environment (not on its command line), its output in `output`.
class Loadgen {
 public:
  Loadgen(const std::vector<std::string>& args, const std::string& token,
          const std::string& output) {
    std::vector<std::string> argv_strings = {LoadgenBinary()};
    argv_strings.insert(argv_strings.end(), args.begin(), args.end());
    pid_ = fork();
    if (pid_ == 0) {
      std::freopen(output.c_str(), "w", stdout);
      std::freopen(output.c_str(), "a", stderr);
      setenv("GYROCOMP_TOKEN", token.c_str(), 1);
      std::vector<char*> argv;
      for (std::string& a : argv_strings) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
  }
  ~Loadgen() {
    if (pid_ > 0) Kill();
  }
  // Waits for the process; its exit code, or -1 when it did not exit.
  int Wait() {
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  void Kill() {
    kill(pid_, SIGKILL);
    Wait();
  }

 private:
  pid_t pid_ = -1;
};

class SecuredLoadTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(LoadgenBinary())) {
      GTEST_SKIP() << LoadgenBinary() << " is not built (GYROCOMP_BUILD_BENCH=OFF)";
    }
    WriteTokensFile(dir_.File("tokens"), std::string(kToken) + " admin loadgen\n" + kOtherToken +
                                             " station other-station\n");
  }
  TempDir dir_;
};

TEST_F(SecuredLoadTest, LoadgenDrivesAMutualTlsServerWithATokenThatNeverReachesTheLog) {
  ASSERT_TRUE(MakeCertificates(dir_)) << ReadText(dir_.File("openssl.log"));
  ServerProcess server(dir_, "tls",
                       {"--tls-cert", dir_.File("server.pem"), "--tls-key", dir_.File("server.key"),
                        "--tls-client-ca", dir_.File("ca.pem"), "--tokens", dir_.File("tokens"),
                        "--log-level", "debug"});
  ASSERT_TRUE(server.running()) << ReadText(server.log_path());
  const std::string target = "127.0.0.1:" + std::to_string(server.port());
  const std::vector<std::string> tls = {"--tls-ca",   dir_.File("ca.pem"),
                                        "--tls-cert", dir_.File("client.pem"),
                                        "--tls-key",  dir_.File("client.key")};
  auto with_tls = [&](std::vector<std::string> args) {
    args.insert(args.begin(), tls.begin(), tls.end());
    return args;
  };

  const std::string compensate_out = dir_.File("compensate.out");
  Loadgen compensate(
      with_tls({"--target", target, "--serial", "SEC-0001", "--duration-s", "2", "--json",
                "compensate", "--streams", "4", "--batch", "50", "--train-first"}),
      kToken, compensate_out);
  EXPECT_EQ(compensate.Wait(), 0) << ReadText(compensate_out);
  const std::string report = ReadText(compensate_out);
  EXPECT_THAT(report, HasSubstr("\"mode\":\"compensate\",\"streams\":4"));
  EXPECT_THAT(report, HasSubstr("\"errors\":0,"));
  EXPECT_THAT(report, HasSubstr("\"mismatched\":0}"));
  EXPECT_THAT(report, Not(HasSubstr("\"batches\":0,")));

  const std::string storm_out = dir_.File("storm.out");
  Loadgen storm(with_tls({"--target", target, "--serial", "SEC-0002", "--json", "train-storm",
                          "--trainings", "3", "--concurrency", "3", "--records", "1"}),
                kToken, storm_out);
  EXPECT_EQ(storm.Wait(), 0) << ReadText(storm_out);
  EXPECT_THAT(ReadText(storm_out), HasSubstr("\"errors\":0,"));

  // Without TLS the same server is out of reach; with TLS but without the
  // token every call is UNAUTHENTICATED.
  const std::string plain_out = dir_.File("plain.out");
  Loadgen plain({"--target", target, "--serial", "SEC-0001", "--duration-s", "1", "--json",
                 "compensate", "--streams", "1", "--max-batches", "1"},
                kToken, plain_out);
  EXPECT_EQ(plain.Wait(), 1) << ReadText(plain_out);
  EXPECT_THAT(ReadText(plain_out), HasSubstr("\"UNAVAILABLE\":1"));
  const std::string no_token_out = dir_.File("no-token.out");
  Loadgen no_token(with_tls({"--target", target, "--serial", "SEC-0001", "--duration-s", "1",
                             "--json", "compensate", "--streams", "1", "--max-batches", "1"}),
                   "", no_token_out);
  EXPECT_EQ(no_token.Wait(), 1) << ReadText(no_token_out);
  EXPECT_THAT(ReadText(no_token_out), HasSubstr("\"UNAUTHENTICATED\":1"));

  // The log, flushed by a clean stop, names the caller and never the token.
  ASSERT_EQ(server.Kill(SIGTERM), 0);
  const std::string log = ReadText(server.log_path());
  EXPECT_THAT(log, HasSubstr("event=train.start serial=SEC-0001"));
  EXPECT_THAT(log, HasSubstr("caller=loadgen"));
  EXPECT_THAT(log, HasSubstr("event=compensate.open serial=SEC-0001"));
  EXPECT_THAT(log, HasSubstr("code=UNAUTHENTICATED"));
  EXPECT_THAT(log, Not(HasSubstr(kToken)));
  EXPECT_THAT(log, Not(HasSubstr(std::string(kToken).substr(0, 16))));
}

// Opens a Compensate stream of serial LIMIT-1 as `token` and keeps it.
struct Stream {
  grpc::ClientContext context;
  std::unique_ptr<grpc::ClientReaderWriter<v1::CompensateRequest, v1::CompensateResponse>> call;
  bool opened = false;
  grpc::Status status;

  Stream(v1::Compensation::Stub& stub, const std::string& token) {
    AddToken(context, token);
    call = stub.Compensate(&context);
    v1::CompensateRequest header;
    *header.mutable_header() = Header("LIMIT-1", 1);
    v1::CompensateResponse response;
    opened = call->Write(header) && call->Read(&response);
    if (!opened) status = call->Finish();
  }
  grpc::Status Close() {
    call->WritesDone();
    return call->Finish();
  }
};

TEST_F(SecuredLoadTest, AKilledClientsStreamSlotsComeBack) {
  constexpr int kLimit = 4;
  ServerOptions options = TestOptions(dir_);
  options.tokens_path = dir_.File("tokens");
  options.max_streams_per_client = kLimit;
  TestServer server(options);
  ASSERT_TRUE(server.ok()) << server.start_status();
  auto stub = v1::Compensation::NewStub(server.Channel());
  const std::vector<v1::SampleBatch> batches = RecordsToBatches(SimRecords("LIMIT-1", 1, 6), 100);
  v1::TrainSpec spec = LinearSpec("LIMIT-1");
  spec.set_set_alias("production");  // what the load generator compensates with
  ASSERT_TRUE(Train(*stub, spec, batches, kToken).status.ok());
  Stream other(*stub, kOtherToken);
  ASSERT_TRUE(other.opened) << other.status.error_message();

  // The load generator takes all four of its token's streams and holds
  // them (60 s of load; it is killed long before).
  Loadgen load(
      {"--target", server.address(), "--serial", "LIMIT-1", "--duration-s", "60", "--channels", "2",
       "compensate", "--streams", std::to_string(kLimit), "--batch", "10"},
      kToken, dir_.File("load.out"));
  // Wait for its streams on the server's open-stream gauge: a probe stream
  // would take a slot the load generator may not have reached yet, and its
  // refused stream would not come back.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  auto open_streams = [&] {
    return server.server().metrics().open_streams(ServerMetrics::Stream::kCompensate);
  };
  while (open_streams() < kLimit + 1 && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_EQ(open_streams(), kLimit + 1) << ReadText(dir_.File("load.out"));
  // Its token has every stream it may have.
  Stream probe(*stub, kToken);
  ASSERT_FALSE(probe.opened);
  EXPECT_EQ(probe.status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED)
      << probe.status.error_message();
  EXPECT_THAT(probe.status.error_message(), HasSubstr("token \"loadgen\""));

  // SIGKILL: no cancel, no goodbye; the kernel closes its connections.
  load.Kill();
  const auto slots_back_by = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  std::vector<std::unique_ptr<Stream>> again;
  while (static_cast<int>(again.size()) < kLimit &&
         std::chrono::steady_clock::now() < slots_back_by) {
    auto stream = std::make_unique<Stream>(*stub, kToken);
    if (stream->opened) {
      again.push_back(std::move(stream));
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  ASSERT_EQ(static_cast<int>(again.size()), kLimit) << "slots not back after the kill";
  Stream over(*stub, kToken);
  EXPECT_EQ(over.status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);

  // The other client's stream was never disturbed.
  v1::CompensateRequest request;
  *request.mutable_batch() = batches[0];
  v1::CompensateResponse response;
  ASSERT_TRUE(other.call->Write(request) && other.call->Read(&response));
  EXPECT_EQ(response.batch().compensated_bias_hz_size(), batches[0].t_s_size());
  EXPECT_TRUE(other.Close().ok());
  for (auto& s : again) EXPECT_TRUE(s->Close().ok());
}

}  // namespace
}  // namespace gyrocomp::testing
