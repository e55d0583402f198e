// The live path over a real gRPC TCP loopback: a Compensate stream fed a
// record with an intensity glitch, a stuck monitor and a gap answers
// exactly what core's live path (and so `gyrocomp score` / Evaluate)
// computes, flags included; a stream at another sample period is refused
// naming both periods unless its header allows it.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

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
    TrainCall trained = Train(*compensation_, LinearSpec(kSerial),
                              RecordsToBatches(SimRecords(kSerial, 3, 11), 128));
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
  const std::vector<v1::SampleBatch> batches = RecordsToBatches({faulty}, 37);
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

// An intensity that leaves the training range (a monitor drifting, a bench
// run hotter than training) is flagged over the wire on exactly the samples
// outside the range plus the 10 % margin, as core's live path flags them.
TEST_F(LiveFaultsTest, IntensityOutsideTheTrainingRangeIsFlaggedOverTcp) {
  const Model model = StoredModel();
  const double top = model.normaliser.intensity_max_v;
  const double span = model.normaliser.intensity_span_v();
  Record rec = SimRecords(kSerial, 1, 79, 1200.0).front();
  // From sample 800 on, a slow rise to half a span above the training top.
  for (std::size_t t = 800; t < rec.size(); ++t) {
    const double x = std::min(1.0, static_cast<double>(t - 800) / 300.0);
    rec.intensity_v[t] += x * (top + 0.5 * span - rec.intensity_v[800]);
  }
  CompensateCall call = Compensate(
      *compensation_, CompensateRequests(Header(kSerial, 1), RecordsToBatches({rec}, 64)));
  ASSERT_TRUE(call.status.ok()) << call.status.error_message();
  const LiveRun expected = RunLive(model, rec);
  std::size_t i = 0, flagged = 0;
  for (const v1::CompensatedBatch& got : call.batches) {
    for (int j = 0; j < got.t_s_size(); ++j, ++i) {
      ASSERT_EQ(got.flags(j), expected.flags[i]) << i;
      const bool outside = rec.intensity_v[i] > top + 0.1 * span ||
                           rec.intensity_v[i] < model.normaliser.intensity_min_v - 0.1 * span;
      ASSERT_EQ((got.flags(j) & sample_flags::kIntensityOutOfRange) != 0, outside) << i;
      flagged += outside;
    }
  }
  EXPECT_EQ(i, rec.size());
  EXPECT_GT(flagged, 100u);
}

// An ensemble model gives a confidence: the stream says so when it opens,
// and every batch carries the same drift_sigma_hz as core's live path; the
// training result reports the calibration.
TEST_F(LiveFaultsTest, AnEnsembleModelAnswersWithItsConfidence) {
  constexpr char kEnsemble[] = "GYRO-LIVE-02";
  v1::TrainSpec spec = LinearSpec(kEnsemble);
  spec.set_recipe("oe");
  (*spec.mutable_recipe_options())["restarts"] = "4";
  (*spec.mutable_recipe_options())["ensemble"] = "4";
  TrainCall trained =
      Train(*compensation_, spec, RecordsToBatches(SimRecords(kEnsemble, 3, 21), 128));
  ASSERT_TRUE(trained.status.ok()) << trained.status.error_message();
  EXPECT_GT(trained.result.confidence_scale(), 0.0);
  // The held-out share at the cross-validated level: at least 68.27 %.
  EXPECT_GE(trained.result.confidence_coverage(), 0.6827);
  EXPECT_LE(trained.result.confidence_coverage(), 0.96);
  EXPECT_GT(trained.result.confidence_samples(), 0);

  grpc::ClientContext context;
  v1::GetModelRequest request;
  request.set_serial(kEnsemble);
  request.mutable_selector()->set_version(1);
  request.set_include_model(true);
  v1::GetModelResponse response;
  ASSERT_TRUE(registry_->GetModel(&context, request, &response).ok());
  const Model model = DecodeModel(response.model()).value();
  EXPECT_EQ(model.confidence_scale, trained.result.confidence_scale());

  const Record rec = SimRecords(kEnsemble, 1, 22, 1200.0).front();
  CompensateCall call = Compensate(
      *compensation_, CompensateRequests(Header(kEnsemble, 1), RecordsToBatches({rec}, 50)));
  ASSERT_TRUE(call.status.ok()) << call.status.error_message();
  EXPECT_TRUE(call.opened.has_confidence());
  const LiveRun expected = RunLive(model, rec);
  ASSERT_EQ(expected.drift_sigma_hz.size(), rec.size());
  std::size_t i = 0;
  for (const v1::CompensatedBatch& got : call.batches) {
    ASSERT_EQ(got.drift_sigma_hz_size(), got.t_s_size());
    for (int j = 0; j < got.t_s_size(); ++j, ++i) {
      ASSERT_EQ(got.drift_sigma_hz(j), expected.drift_sigma_hz[i]) << i;
    }
  }
  EXPECT_EQ(i, rec.size());
  EXPECT_GT(expected.drift_sigma_hz.back(), 0.0);

  // A one-member model gives none.
  CompensateCall plain = Compensate(
      *compensation_, CompensateRequests(Header(kSerial, 1), RecordsToBatches({rec}, 50)));
  ASSERT_TRUE(plain.status.ok());
  EXPECT_FALSE(plain.opened.has_confidence());
  EXPECT_EQ(plain.batches.front().drift_sigma_hz_size(), 0);
}

TEST_F(LiveFaultsTest, AnotherSamplePeriodIsRefusedUnlessAllowed) {
  Record fast = SimRecords(kSerial, 1, 78, 600.0).front();
  for (double& t : fast.t_s) t *= 0.1;  // a 10 Hz bench
  const std::vector<v1::SampleBatch> batches = RecordsToBatches({fast}, 100);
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
