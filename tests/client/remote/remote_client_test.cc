// gyrocomp::Client against a real gyrocomp-server on loopback: training,
// compensation, evaluation and the LocalCompensator's bit-identity.

#include <bit>
#include <cstdint>
#include <string>
#include <vector>

#include "client/client.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "local/local_compensator.h"
#include "tests/client/remote/test_data.h"
#include "tests/testutil/server_process.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::IsOk;
using ::gyrocomp::testing::ServerProcess;
using ::gyrocomp::testing::StatusIs;
using ::testing::HasSubstr;

// Fast, deterministic training for tests: linear least squares.
TrainSpec LinearSpec(const std::string& serial) {
  TrainSpec spec;
  spec.serial = serial;
  spec.recipe = "linear";
  spec.station_id = "test-station";
  spec.notes = "client test";
  return spec;
}

class RemoteClientTest : public ::testing::Test {
 protected:
  void SetUp() override {
    GYRO_ASSERT_OK_AND_ASSIGN(server_, ServerProcess::Start());
    ClientOptions options;
    options.addresses = {server_->address()};
    options.batch_samples = 100;  // several batches per record
    GYRO_ASSERT_OK_AND_ASSIGN(client_, Client::Create(options));
  }

  std::unique_ptr<ServerProcess> server_;
  std::unique_ptr<Client> client_;
};

void ExpectBitIdentical(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(std::bit_cast<std::uint64_t>(a[i]), std::bit_cast<std::uint64_t>(b[i]))
        << "sample " << i << ": " << a[i] << " vs " << b[i];
  }
}

TEST_F(RemoteClientTest, TrainReportsProgressAndStoresVersionOne) {
  const std::vector<Record> records = testing::StartupRecords("GYRO-C1", 2);
  ASSERT_EQ(records.size(), 2u);
  TrainSpec spec = LinearSpec("GYRO-C1");
  spec.set_alias = "candidate";
  int uploads = 0;
  UploadProgress last_upload;
  int progress_events = 0;
  TrainCallbacks callbacks;
  callbacks.on_upload = [&](const UploadProgress& p) {
    ++uploads;
    last_upload = p;
    return true;
  };
  callbacks.on_progress = [&](const TrainProgress&) {
    ++progress_events;
    return true;
  };
  GYRO_ASSERT_OK_AND_ASSIGN(TrainResult result, client_->Train(spec, records, callbacks));
  EXPECT_EQ(result.serial, "GYRO-C1");
  EXPECT_EQ(result.version, 1);
  EXPECT_EQ(result.recipe, "linear");
  EXPECT_EQ(result.num_records, 2);
  EXPECT_EQ(result.num_samples, static_cast<std::int64_t>(records[0].size() + records[1].size()));
  EXPECT_EQ(result.alias_set, "candidate");
  EXPECT_EQ(result.data_fingerprint.size(), 64u);
  // 600 samples per record in batches of 100: 12 batches, then "done".
  EXPECT_EQ(uploads, 13);
  EXPECT_TRUE(last_upload.done);
  EXPECT_EQ(last_upload.samples_sent, result.num_samples);
  EXPECT_EQ(last_upload.records_sent, 2);
  EXPECT_GE(progress_events, 1);

  GYRO_ASSERT_OK_AND_ASSIGN(ModelDetails details,
                            client_->GetModel("GYRO-C1", ModelSelector::Alias("candidate")));
  EXPECT_EQ(details.info.version, 1);
  EXPECT_EQ(details.info.station, "test-station");
  EXPECT_EQ(details.info.notes, "client test");
  EXPECT_EQ(details.info.data_fingerprint, result.data_fingerprint);
  EXPECT_THAT(details.aliases, ::testing::ElementsAre("candidate"));
  EXPECT_TRUE(details.model_bytes.empty());
}

TEST_F(RemoteClientTest, CancellingTrainingStoresNothing) {
  const std::vector<Record> records = testing::StartupRecords("GYRO-C2", 1);
  TrainCallbacks callbacks;
  callbacks.on_upload = [](const UploadProgress& p) { return p.samples_sent < 300; };
  EXPECT_THAT(client_->Train(LinearSpec("GYRO-C2"), records, callbacks),
              StatusIs(absl::StatusCode::kCancelled));
  EXPECT_THAT(client_->ListModels("GYRO-C2"), StatusIs(absl::StatusCode::kNotFound));
}

TEST_F(RemoteClientTest, TrainRejectsBadSamplesWithServerMessage) {
  std::vector<Record> records = testing::StartupRecords("GYRO-C3", 1);
  // The client checks records before sending anything.
  records[0].bias_hz[118] = std::nan("");
  EXPECT_THAT(client_->Train(LinearSpec("GYRO-C3"), records),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("sample 118")));
  // Valid samples, but far too few to train on: the server says so.
  Record tiny = testing::StartupRecords("GYRO-C3", 1)[0];
  tiny.t_s.resize(3);
  tiny.bias_hz.resize(3);
  tiny.intensity_v.resize(3);
  tiny.temperature_c.resize(3);
  tiny.current_ma.resize(3);
  EXPECT_THAT(client_->Train(LinearSpec("GYRO-C3"), {tiny}),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("too few samples")));
  std::vector<Record> good = testing::StartupRecords("GYRO-C3", 1);
  TrainSpec spec = LinearSpec("GYRO-C3");
  spec.recipe = "no-such-recipe";
  EXPECT_THAT(client_->Train(spec, good),
              StatusIs(absl::StatusCode::kNotFound, HasSubstr("no-such-recipe")));
  spec.recipe = "linear";
  spec.serial = "bad serial with spaces";
  EXPECT_THAT(client_->Train(spec, good), StatusIs(absl::StatusCode::kInvalidArgument));
}

TEST_F(RemoteClientTest, LocalCompensatorIsBitIdenticalToServerCompensate) {
  const std::vector<Record> train = testing::StartupRecords("GYRO-C4", 2);
  TrainSpec spec = LinearSpec("GYRO-C4");
  spec.recipe = "paper";  // a 3x5x1 tanh network
  spec.recipe_options = {{"max_epochs", "40"}};
  GYRO_ASSERT_OK_AND_ASSIGN(TrainResult trained, client_->Train(spec, train));

  const std::vector<Record> test = testing::StartupRecords("GYRO-C4", 2, /*first_seed=*/100);
  CompensateStreamInfo info;
  GYRO_ASSERT_OK_AND_ASSIGN(
      Compensation remote,
      client_->CompensateRecord("GYRO-C4", ModelSelector::Latest(), test[0], &info));
  EXPECT_EQ(info.version, trained.version);
  EXPECT_EQ(info.serial, "GYRO-C4");
  EXPECT_EQ(info.resolved_from, "latest");

  GYRO_ASSERT_OK_AND_ASSIGN(ExportedModelFile exported,
                            client_->ExportModel("GYRO-C4", ModelSelector::Version(1)));
  EXPECT_EQ(exported.file_name, "GYRO-C4_v1.gyroexp");
  GYRO_ASSERT_OK_AND_ASSIGN(LocalCompensator local,
                            LocalCompensator::FromExportFile(exported.file_bytes));
  EXPECT_EQ(local.info().serial, "GYRO-C4");
  EXPECT_EQ(local.info().version, 1);
  GYRO_ASSERT_OK_AND_ASSIGN(Compensation offline, local.CompensateRecord(test[0]));
  ExpectBitIdentical(offline.compensated_bias_hz, remote.compensated_bias_hz);
  ExpectBitIdentical(offline.predicted_drift_hz, remote.predicted_drift_hz);
  // The drift is not trivially zero: the model does something.
  EXPECT_NE(remote.predicted_drift_hz.back(), 0.0);

  // The same through a stream of two records in uneven batches, against
  // the model bytes fetched with GetModel.
  GYRO_ASSERT_OK_AND_ASSIGN(LocalCompensator fetched,
                            client_->FetchLocalCompensator("GYRO-C4", ModelSelector::Version(1)));
  GYRO_ASSERT_OK_AND_ASSIGN(auto stream,
                            client_->OpenCompensateStream("GYRO-C4", ModelSelector::Version(1)));
  LocalCompensator::Stream local_stream = fetched.OpenStream();
  for (std::uint32_t r = 0; r < test.size(); ++r) {
    for (const SampleBatch& batch : SplitRecord(test[r], r, 77)) {
      GYRO_ASSERT_OK_AND_ASSIGN(CompensatedBatch server_out, stream->Process(batch));
      GYRO_ASSERT_OK_AND_ASSIGN(CompensatedBatch local_out, local_stream.Process(batch));
      EXPECT_EQ(server_out.record_index, r);
      ExpectBitIdentical(server_out.t_s, batch.t_s);
      ExpectBitIdentical(local_out.compensated_bias_hz, server_out.compensated_bias_hz);
      ExpectBitIdentical(local_out.predicted_drift_hz, server_out.predicted_drift_hz);
    }
  }
  EXPECT_THAT(stream->Finish(), IsOk());
}

TEST_F(RemoteClientTest, CompensateStreamErrorsCarryServerCodeAndMessage) {
  EXPECT_THAT(client_->OpenCompensateStream("NO-SUCH-GYRO"),
              StatusIs(absl::StatusCode::kNotFound, HasSubstr("NO-SUCH-GYRO")));
  const std::vector<Record> records = testing::StartupRecords("GYRO-C5", 1);
  ASSERT_THAT(client_->Train(LinearSpec("GYRO-C5"), records), IsOk());
  // No production alias yet: the default selector finds nothing.
  EXPECT_THAT(client_->OpenCompensateStream("GYRO-C5"),
              StatusIs(absl::StatusCode::kNotFound, HasSubstr("production")));

  GYRO_ASSERT_OK_AND_ASSIGN(auto stream,
                            client_->OpenCompensateStream("GYRO-C5", ModelSelector::Latest()));
  SampleBatch batch = SplitRecord(records[0], 0, 50)[0];
  ASSERT_THAT(stream->Process(batch), IsOk());
  SampleBatch bad = SplitRecord(records[0], 0, 50)[1];
  bad.intensity_v[7] = std::nan("");
  EXPECT_THAT(stream->Process(bad),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("sample 57")));
  EXPECT_THAT(stream->Finish(), StatusIs(absl::StatusCode::kInvalidArgument));
}

TEST_F(RemoteClientTest, EvaluateScoresEachRecordAndOverall) {
  const std::vector<Record> train = testing::StartupRecords("GYRO-C6", 2);
  ASSERT_THAT(client_->Train(LinearSpec("GYRO-C6"), train), IsOk());
  const std::vector<Record> test = testing::StartupRecords("GYRO-C6", 2, /*first_seed=*/50);
  GYRO_ASSERT_OK_AND_ASSIGN(EvaluateResult result,
                            client_->Evaluate("GYRO-C6", ModelSelector::Version(1), test));
  EXPECT_EQ(result.serial, "GYRO-C6");
  EXPECT_EQ(result.version, 1);
  ASSERT_EQ(result.records.size(), 2u);
  EXPECT_EQ(result.records[0].name, test[0].name);
  EXPECT_EQ(result.records[1].name, test[1].name);
  for (const EvaluatedRecord& r : result.records) {
    EXPECT_GT(r.num_samples, 500);
    EXPECT_GT(r.std_before_hz, 0.0);
    EXPECT_DOUBLE_EQ(r.ratio, r.std_after_hz / r.std_before_hz);
    EXPECT_FALSE(r.allan.empty());
    EXPECT_TRUE(r.stability_10s_before_hz.has_value());
  }
  EXPECT_EQ(result.overall.num_samples,
            result.records[0].num_samples + result.records[1].num_samples);
  // A start-up record is dominated by intensity-driven drift: even the
  // linear model removes much of it.
  EXPECT_LT(result.overall.ratio, 0.8);

  EXPECT_THAT(client_->Evaluate("GYRO-C6", ModelSelector::Version(9), test),
              StatusIs(absl::StatusCode::kNotFound));
  EXPECT_THAT(client_->Evaluate("GYRO-C6", ModelSelector::Version(1), {}),
              StatusIs(absl::StatusCode::kInvalidArgument));
}

}  // namespace
}  // namespace gyrocomp
