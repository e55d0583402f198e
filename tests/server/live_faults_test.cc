// The live path over a real gRPC TCP loopback: a Compensate stream fed a
// record with an intensity glitch, a stuck monitor and a gap answers
// exactly what core's live path (and so `gyrocomp score` / Evaluate)
// computes, flags included; a stream at another sample period is refused
// naming both periods unless its header allows it.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/live/live_score.h"
#include "core/live/sample_flags.h"
#include "core/model/model_codec.h"
#include "tests/server/test_server.h"

namespace gyrocomp::testing {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

class LiveFaultsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    server_ = std::make_unique<TestServer>(TestOptions(dir_));
    ASSERT_TRUE(server_->ok()) << server_->start_status();
    compensation_ = v1::Compensation::NewStub(server_->Channel());
    registry_ = v1::Registry::NewStub(server_->Channel());
    TrainCall trained =
        Train(*compensation_, LinearSpec(kSerial), ToBatches(SimRecords(kSerial, 3, 11), 128));
    ASSERT_TRUE(trained.status.ok()) << trained.status.error_message();
  }

  Model StoredModel() {
    grpc::ClientContext context;
    v1::GetModelRequest request;
    request.set_serial(kSerial);
    request.mutable_selector()->set_version(1);
    request.set_include_model(true);
    v1::GetModelResponse response;
    EXPECT_TRUE(registry_->GetModel(&context, request, &response).ok());
    return DecodeModel(response.model()).value();
  }

  static constexpr char kSerial[] = "GYRO-LIVE-01";
  TempDir dir_;
  std::unique_ptr<TestServer> server_;
  std::unique_ptr<v1::Compensation::Stub> compensation_;
  std::unique_ptr<v1::Registry::Stub> registry_;
};

TEST_F(LiveFaultsTest, FaultyRecordOverTcpEqualsTheCoreLivePath) {
  Record raw = SimRecords(kSerial, 1, 77, 1200.0).front();
  raw.intensity_v[200] *= 1.005;                                                  // glitch
  for (int k = 1; k <= 20; ++k) raw.intensity_v[400 + k] = raw.intensity_v[400];  // stuck
  Record faulty;
  for (std::size_t t = 0; t < raw.size(); ++t) {
    if (t >= 600 && t < 700) continue;  // a 100 s gap
    faulty.t_s.push_back(raw.t_s[t]);
    faulty.bias_hz.push_back(raw.bias_hz[t]);
    faulty.intensity_v.push_back(raw.intensity_v[t]);
  }
  const std::vector<v1::SampleBatch> batches = ToBatches({faulty}, 37);
  v1::StreamHeader header = Header(kSerial, 1);
  CompensateCall call = Compensate(*compensation_, CompensateRequests(header, batches));
  ASSERT_TRUE(call.status.ok()) << call.status.error_message();
  const LiveRun expected = RunLive(StoredModel(), faulty);
  EXPECT_GE(expected.counts.glitch_samples, 1);
  EXPECT_EQ(expected.counts.stuck_samples, 20);
  EXPECT_EQ(expected.counts.gaps, 1);
  std::size_t i = 0;
  bool gap_flagged = false;
  for (const v1::CompensatedBatch& got : call.batches) {
    ASSERT_EQ(got.flags_size(), got.t_s_size());
    for (int j = 0; j < got.t_s_size(); ++j, ++i) {
      ASSERT_EQ(got.compensated_bias_hz(j), expected.compensation.compensated_bias_hz[i]) << i;
      ASSERT_EQ(got.predicted_drift_hz(j), expected.compensation.predicted_drift_hz[i]) << i;
      ASSERT_EQ(got.flags(j), expected.flags[i]) << i;
      gap_flagged |= (got.flags(j) & sample_flags::kGapBridged) != 0;
    }
  }
  EXPECT_EQ(i, faulty.size());
  EXPECT_TRUE(gap_flagged);
}

TEST_F(LiveFaultsTest, AnotherSamplePeriodIsRefusedUnlessAllowed) {
  Record fast = SimRecords(kSerial, 1, 78, 600.0).front();
  for (double& t : fast.t_s) t *= 0.1;  // a 10 Hz bench
  const std::vector<v1::SampleBatch> batches = ToBatches({fast}, 100);
  CompensateCall refused =
      Compensate(*compensation_, CompensateRequests(Header(kSerial, 1), batches));
  EXPECT_EQ(refused.status.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_THAT(
      refused.status.error_message(),
      AllOf(HasSubstr("sample 5: sample period 0.1 s"),
            HasSubstr("1 s of model GYRO-LIVE-01 version 1"), HasSubstr("allow_period_mismatch")));
  EXPECT_TRUE(refused.batches.empty());

  v1::StreamHeader allowed = Header(kSerial, 1);
  allowed.set_allow_period_mismatch(true);
  CompensateCall call = Compensate(*compensation_, CompensateRequests(allowed, batches));
  EXPECT_TRUE(call.status.ok()) << call.status.error_message();
  EXPECT_EQ(call.batches.size(), batches.size());
}

}  // namespace
}  // namespace gyrocomp::testing
