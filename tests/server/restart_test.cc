// The real gyrocomp-server binary as a subprocess: kill -9 while it trains,
// start it again on the same registry; and a graceful SIGTERM.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <thread>

#include "core/model/model_codec.h"
#include "registry/sqlite_registry.h"
#include "tests/server/test_server.h"
#include "tests/testutil/server_process.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::testing {
namespace {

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
      TrainCall call = Train(*compensation, spec, RecordsToBatches(data, 300));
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
    for (const v1::SampleBatch& b : RecordsToBatches(data, 300)) {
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
    CompensateCall call = Compensate(
        *compensation, CompensateRequests(Header(serial, v), RecordsToBatches(data, 300)));
    ASSERT_TRUE(call.status.ok()) << call.status.error_message();
    EXPECT_EQ(call.opened.version(), v);
  }
  TrainCall next = Train(*compensation, LinearSpec(serial), RecordsToBatches(data, 300));
  ASSERT_TRUE(next.status.ok()) << next.status.error_message();
  EXPECT_EQ(next.result.version(), 3);
}

TEST(RestartTest, SigtermShutsDownCleanly) {
  TempDir dir;
  ServerProcess server(dir, "t");
  ASSERT_TRUE(server.running());
  auto compensation = v1::Compensation::NewStub(server.Channel());
  ASSERT_TRUE(Train(*compensation, LinearSpec("GYRO-TERM"),
                    RecordsToBatches(SimRecords("GYRO-TERM", 2, 1), 600))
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
