// Train -> alias -> compensate -> evaluate over TCP loopback, checked
// against core's own functions on the same data.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/live/evaluate.h"
#include "core/live/live_score.h"
#include "core/model/compensator.h"
#include "core/model/model_codec.h"
#include "tests/server/test_server.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::testing {
namespace {

using ::testing::HasSubstr;

class EndToEndTest : public ::testing::Test {
 protected:
  void SetUp() override {
    server_ = std::make_unique<TestServer>(TestOptions(dir_));
    ASSERT_TRUE(server_->ok()) << server_->start_status();
    channel_ = server_->Channel();
    compensation_ = v1::Compensation::NewStub(channel_);
    registry_ = v1::Registry::NewStub(channel_);
  }

  Model StoredModel(const std::string& serial, std::int64_t version) {
    grpc::ClientContext context;
    v1::GetModelRequest request;
    request.set_serial(serial);
    request.mutable_selector()->set_version(version);
    request.set_include_model(true);
    v1::GetModelResponse response;
    const grpc::Status status = registry_->GetModel(&context, request, &response);
    EXPECT_TRUE(status.ok()) << status.error_message();
    absl::StatusOr<Model> model = DecodeModel(response.model());
    EXPECT_TRUE(model.ok()) << model.status();
    return model.ok() ? *model : Model{};
  }

  grpc::Status SetAlias(const std::string& serial, const std::string& alias, std::int64_t version) {
    grpc::ClientContext context;
    v1::SetAliasRequest request;
    request.set_serial(serial);
    request.set_alias(alias);
    request.set_version(version);
    v1::SetAliasResponse response;
    return registry_->SetAlias(&context, request, &response);
  }

  TempDir dir_;
  std::unique_ptr<TestServer> server_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<v1::Compensation::Stub> compensation_;
  std::unique_ptr<v1::Registry::Stub> registry_;
};

TEST_F(EndToEndTest, TrainAliasCompensateEvaluate) {
  const std::string serial = "GYRO-E2E-01";
  const std::vector<Record> train = SimRecords(serial, 3, 11);
  TrainCall trained = Train(*compensation_, LinearSpec(serial), RecordsToBatches(train, 128));
  ASSERT_TRUE(trained.status.ok()) << trained.status.error_message();
  ASSERT_TRUE(trained.has_result);
  EXPECT_FALSE(trained.progress.empty());  // at least the "queued" report
  EXPECT_EQ(trained.result.version(), 1);
  EXPECT_EQ(trained.result.serial(), serial);
  EXPECT_EQ(trained.result.recipe(), "linear");
  EXPECT_EQ(trained.result.architecture(), "3x1");
  EXPECT_EQ(trained.result.num_records(), 3);
  EXPECT_EQ(trained.result.num_samples(), 1800);
  EXPECT_EQ(trained.result.data_fingerprint().size(), 64u);
  EXPECT_GT(trained.result.heldout_ratio(), 0.0);

  // No alias yet: the default selector (production) is NOT_FOUND.
  const std::vector<Record> test = SimRecords(serial, 2, 99);
  const std::vector<v1::SampleBatch> test_batches = RecordsToBatches(test, 100);
  CompensateCall before =
      Compensate(*compensation_, CompensateRequests(Header(serial), test_batches));
  EXPECT_EQ(before.status.error_code(), grpc::StatusCode::NOT_FOUND);

  ASSERT_TRUE(SetAlias(serial, "production", 1).ok());
  CompensateCall comp =
      Compensate(*compensation_, CompensateRequests(Header(serial), test_batches));
  ASSERT_TRUE(comp.status.ok()) << comp.status.error_message();
  ASSERT_TRUE(comp.has_opened);
  EXPECT_EQ(comp.opened.version(), 1);
  EXPECT_EQ(comp.opened.resolved_from(), "alias production");
  ASSERT_EQ(comp.batches.size(), test_batches.size());

  // Bit-identical to core's whole-record compensation on each record.
  const Model model = StoredModel(serial, 1);
  std::size_t b = 0;
  for (std::size_t k = 0; k < test.size(); ++k) {
    const Compensation expected = RunLive(model, test[k]).compensation;
    std::size_t i = 0;
    while (i < test[k].size()) {
      const v1::CompensatedBatch& got = comp.batches[b++];
      ASSERT_EQ(got.record_index(), k);
      ASSERT_EQ(got.t_s_size(), test_batches[b - 1].t_s_size());
      for (int j = 0; j < got.t_s_size(); ++j, ++i) {
        ASSERT_EQ(got.t_s(j), test[k].t_s[i]);
        ASSERT_EQ(got.compensated_bias_hz(j), expected.compensated_bias_hz[i]) << k << "/" << i;
        ASSERT_EQ(got.predicted_drift_hz(j), expected.predicted_drift_hz[i]) << k << "/" << i;
      }
    }
  }

  // Evaluate equals core's EvaluateModel (what `gyrocomp score` reports).
  EvaluateCall eval = Evaluate(*compensation_, EvaluateRequests(Header(serial), test_batches));
  ASSERT_TRUE(eval.status.ok()) << eval.status.error_message();
  GYRO_ASSERT_OK_AND_ASSIGN(const Evaluation expected, EvaluateModel(model, test));
  EXPECT_EQ(eval.response.version(), 1);
  ASSERT_EQ(eval.response.records_size(), 2);
  for (int k = 0; k < 2; ++k) {
    const v1::RecordScore& got = eval.response.records(k);
    const RecordScore& want = expected.records[static_cast<std::size_t>(k)].score;
    EXPECT_EQ(got.name(), test[static_cast<std::size_t>(k)].name);
    EXPECT_EQ(got.num_samples(), want.num_samples);
    EXPECT_EQ(got.std_before_hz(), want.std_before_hz);
    EXPECT_EQ(got.std_after_hz(), want.std_after_hz);
    EXPECT_EQ(got.ratio(), want.ratio);
    EXPECT_EQ(got.step_rmse_hz(), want.step_rmse_hz);
    ASSERT_TRUE(want.stability_10s_before_hz.has_value());
    EXPECT_EQ(got.stability_10s_before_hz().value(), *want.stability_10s_before_hz);
    EXPECT_EQ(got.stability_10s_after_hz().value(), *want.stability_10s_after_hz);
    EXPECT_EQ(got.stability_100s_before_hz().value(), *want.stability_100s_before_hz);
    EXPECT_EQ(got.stability_100s_after_hz().value(), *want.stability_100s_after_hz);
    ASSERT_EQ(got.allan_size(), static_cast<int>(want.adev_before.size()));
    for (int p = 0; p < got.allan_size(); ++p) {
      EXPECT_EQ(got.allan(p).tau_s(), want.adev_before[static_cast<std::size_t>(p)].tau_s);
      EXPECT_EQ(got.allan(p).adev_before_hz(),
                want.adev_before[static_cast<std::size_t>(p)].adev_hz);
      EXPECT_EQ(got.allan(p).adev_after_hz(), want.adev_after[static_cast<std::size_t>(p)].adev_hz);
    }
  }
  EXPECT_EQ(eval.response.overall().std_before_hz(), expected.overall.std_before_hz);
  EXPECT_EQ(eval.response.overall().std_after_hz(), expected.overall.std_after_hz);
  EXPECT_EQ(eval.response.overall().ratio(), expected.overall.ratio);
  EXPECT_EQ(eval.response.overall().step_rmse_hz(), expected.overall.step_rmse_hz);
}

TEST_F(EndToEndTest, StreamStaysOnItsVersionWhenTheAliasMoves) {
  const std::string serial = "GYRO-E2E-02";
  const std::vector<Record> data = SimRecords(serial, 2, 5);
  ASSERT_TRUE(Train(*compensation_, LinearSpec(serial), RecordsToBatches(data, 600)).status.ok());
  v1::TrainSpec second = LinearSpec(serial);
  (*second.mutable_recipe_options())["validation_fraction"] = "0.3";
  TrainCall v2 = Train(*compensation_, second, RecordsToBatches(SimRecords(serial, 2, 50), 600));
  ASSERT_TRUE(v2.status.ok()) << v2.status.error_message();
  EXPECT_EQ(v2.result.version(), 2);
  ASSERT_TRUE(SetAlias(serial, "production", 1).ok());

  grpc::ClientContext context;
  auto stream = compensation_->Compensate(&context);
  v1::CompensateRequest request;
  *request.mutable_header() = Header(serial);
  ASSERT_TRUE(stream->Write(request));
  v1::CompensateResponse response;
  ASSERT_TRUE(stream->Read(&response));
  EXPECT_EQ(response.opened().version(), 1);

  const std::vector<v1::SampleBatch> batches = RecordsToBatches({data[0]}, 200);
  const Model v1_model = StoredModel(serial, 1);
  const Compensation expected = RunLive(v1_model, data[0]).compensation;
  int i = 0;
  for (std::size_t b = 0; b < batches.size(); ++b) {
    if (b == 1) {
      ASSERT_TRUE(SetAlias(serial, "production", 2).ok());  // mid-stream move
    }
    *request.mutable_batch() = batches[b];
    ASSERT_TRUE(stream->Write(request));
    ASSERT_TRUE(stream->Read(&response));
    for (double c : response.batch().compensated_bias_hz()) {
      ASSERT_EQ(c, expected.compensated_bias_hz[static_cast<std::size_t>(i)])
          << "sample " << i << " batch " << b;
      ++i;
    }
  }
  stream->WritesDone();
  EXPECT_TRUE(stream->Finish().ok());

  // A new stream now gets version 2.
  CompensateCall later = Compensate(*compensation_, CompensateRequests(Header(serial), batches));
  ASSERT_TRUE(later.status.ok());
  EXPECT_EQ(later.opened.version(), 2);
}

TEST_F(EndToEndTest, NewRecordResetsTheCompensationState) {
  const std::string serial = "GYRO-E2E-03";
  const std::vector<Record> data = SimRecords(serial, 2, 8);
  TrainCall trained = Train(*compensation_, LinearSpec(serial), RecordsToBatches(data, 600));
  ASSERT_TRUE(trained.status.ok());
  // The same record sent twice as records 0 and 1 compensates identically.
  std::vector<v1::SampleBatch> twice = RecordsToBatches({data[0], data[0]}, 250);
  CompensateCall comp = Compensate(*compensation_, CompensateRequests(Header(serial, 1), twice));
  ASSERT_TRUE(comp.status.ok()) << comp.status.error_message();
  ASSERT_EQ(comp.batches.size() % 2, 0u);
  const std::size_t half = comp.batches.size() / 2;
  for (std::size_t b = 0; b < half; ++b) {
    EXPECT_EQ(comp.batches[b].record_index(), 0u);
    EXPECT_EQ(comp.batches[half + b].record_index(), 1u);
    for (int j = 0; j < comp.batches[b].compensated_bias_hz_size(); ++j) {
      ASSERT_EQ(comp.batches[b].compensated_bias_hz(j),
                comp.batches[half + b].compensated_bias_hz(j));
    }
  }
}

TEST_F(EndToEndTest, LatestAndExplicitVersionSelectors) {
  const std::string serial = "GYRO-E2E-04";
  const std::vector<Record> data = SimRecords(serial, 2, 3);
  ASSERT_TRUE(Train(*compensation_, LinearSpec(serial), RecordsToBatches(data, 600)).status.ok());
  v1::StreamHeader latest = Header(serial);
  latest.mutable_selector()->set_latest(true);
  CompensateCall a =
      Compensate(*compensation_, CompensateRequests(latest, RecordsToBatches(data, 600)));
  ASSERT_TRUE(a.status.ok());
  EXPECT_EQ(a.opened.version(), 1);
  EXPECT_EQ(a.opened.resolved_from(), "latest");
  CompensateCall b = Compensate(*compensation_, CompensateRequests(Header(serial, 7), {}));
  EXPECT_EQ(b.status.error_code(), grpc::StatusCode::NOT_FOUND);
  v1::StreamHeader alias = Header(serial);
  alias.mutable_selector()->set_alias("candidate");
  CompensateCall c = Compensate(*compensation_, CompensateRequests(alias, {}));
  EXPECT_EQ(c.status.error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_THAT(c.status.error_message(), HasSubstr("candidate"));
}

}  // namespace
}  // namespace gyrocomp::testing
