// A gyro's scale factor through the server over TCP loopback: set at
// training time, read and changed by the Registry service, carried by
// StreamOpened, by every Evaluate score (with the IEEE 952 noise
// coefficients) and by export files.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/live/evaluate.h"
#include "core/metrics/noise_coefficients.h"
#include "core/model/export_file.h"
#include "core/model/model_codec.h"
#include "tests/server/test_server.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::testing {
namespace {

using ::testing::HasSubstr;

class ScaleFactorServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    server_ = std::make_unique<TestServer>(TestOptions(dir_));
    ASSERT_TRUE(server_->ok()) << server_->start_status();
    compensation_ = v1::Compensation::NewStub(server_->Channel());
    registry_ = v1::Registry::NewStub(server_->Channel());
  }

  grpc::Status SetScaleFactor(const v1::SetScaleFactorRequest& request,
                              v1::SetScaleFactorResponse* response) {
    grpc::ClientContext context;
    return registry_->SetScaleFactor(&context, request, response);
  }
  v1::GetScaleFactorResponse GetScaleFactor(const std::string& serial) {
    grpc::ClientContext context;
    v1::GetScaleFactorRequest request;
    request.set_serial(serial);
    v1::GetScaleFactorResponse response;
    const grpc::Status status = registry_->GetScaleFactor(&context, request, &response);
    EXPECT_TRUE(status.ok()) << status.error_message();
    return response;
  }
  Model StoredModel(const std::string& serial) {
    grpc::ClientContext context;
    v1::GetModelRequest request;
    request.set_serial(serial);
    request.mutable_selector()->set_version(1);
    request.set_include_model(true);
    v1::GetModelResponse response;
    EXPECT_TRUE(registry_->GetModel(&context, request, &response).ok());
    absl::StatusOr<Model> model = DecodeModel(response.model());
    EXPECT_TRUE(model.ok()) << model.status();
    return model.ok() ? *model : Model{};
  }

  TempDir dir_;
  std::unique_ptr<TestServer> server_;
  std::unique_ptr<v1::Compensation::Stub> compensation_;
  std::unique_ptr<v1::Registry::Stub> registry_;
};

void ExpectTerm(const v1::NoiseTerm& got, const NoiseTerm& want) {
  EXPECT_EQ(got.identified(), want.identified);
  EXPECT_EQ(got.value(), want.value);
  EXPECT_EQ(got.relative_uncertainty(), want.relative_uncertainty);
  EXPECT_EQ(got.tau_min_s(), want.tau_min_s);
  EXPECT_EQ(got.tau_max_s(), want.tau_max_s);
  EXPECT_EQ(got.num_points(), want.num_points);
}

void ExpectNoise(const v1::NoiseCoefficients& got, const NoiseCoefficients& want) {
  ExpectTerm(got.angle_random_walk(), want.angle_random_walk);
  ExpectTerm(got.bias_instability(), want.bias_instability);
  ExpectTerm(got.rate_random_walk(), want.rate_random_walk);
  ExpectTerm(got.rate_ramp(), want.rate_ramp);
}

TEST_F(ScaleFactorServerTest, TrainEvaluateCompensateExportCarryIt) {
  const std::string serial = "GYRO-SF-01";
  v1::TrainSpec spec = LinearSpec(serial);
  spec.set_arcsec_per_pulse(0.5);  // = 2 Hz per deg/h
  spec.set_set_alias("production");
  TrainCall trained = Train(*compensation_, spec, RecordsToBatches(SimRecords(serial, 3, 21), 256));
  ASSERT_TRUE(trained.status.ok()) << trained.status.error_message();
  ASSERT_TRUE(trained.result.has_training_score());
  EXPECT_EQ(trained.result.training_score().scale_factor_hz_per_deg_per_h(), 2.0);
  EXPECT_EQ(trained.result.training_score().name(), "training records");
  EXPECT_TRUE(trained.result.training_score().noise_before().angle_random_walk().identified());

  v1::GetScaleFactorResponse got = GetScaleFactor(serial);
  EXPECT_EQ(got.hz_per_deg_per_h(), 2.0);
  EXPECT_EQ(got.arcsec_per_pulse(), 0.5);
  ASSERT_EQ(got.history_size(), 1);
  EXPECT_EQ(got.history(0).from_hz_per_deg_per_h(), 0.0);
  EXPECT_EQ(got.history(0).to_hz_per_deg_per_h(), 2.0);

  const std::vector<Record> test = SimRecords(serial, 2, 77);
  const std::vector<v1::SampleBatch> batches = RecordsToBatches(test, 100);
  CompensateCall comp = Compensate(*compensation_, CompensateRequests(Header(serial), batches));
  ASSERT_TRUE(comp.status.ok()) << comp.status.error_message();
  EXPECT_EQ(comp.opened.scale_factor_hz_per_deg_per_h(), 2.0);

  // Evaluate: the scale factor on every score, and the noise coefficients
  // equal core's fit of core's Allan curves.
  EvaluateCall eval = Evaluate(*compensation_, EvaluateRequests(Header(serial), batches));
  ASSERT_TRUE(eval.status.ok()) << eval.status.error_message();
  GYRO_ASSERT_OK_AND_ASSIGN(const Evaluation expected, EvaluateModel(StoredModel(serial), test));
  ASSERT_EQ(eval.response.records_size(), 2);
  for (int k = 0; k < 2; ++k) {
    const v1::RecordScore& r = eval.response.records(k);
    EXPECT_EQ(r.scale_factor_hz_per_deg_per_h(), 2.0);
    ExpectNoise(r.noise_before(), expected.records[static_cast<std::size_t>(k)].score.noise_before);
    ExpectNoise(r.noise_after(), expected.records[static_cast<std::size_t>(k)].score.noise_after);
  }
  EXPECT_EQ(eval.response.overall().scale_factor_hz_per_deg_per_h(), 2.0);
  ExpectNoise(eval.response.overall().noise_before(), expected.overall.noise_before);
  ExpectNoise(eval.response.overall().noise_after(), expected.overall.noise_after);
  EXPECT_TRUE(eval.response.overall().noise_before().angle_random_walk().identified());

  // A change through the Registry service is recorded and seen by the next
  // Evaluate and by an export file.
  v1::SetScaleFactorRequest set;
  set.set_serial(serial);
  set.set_hz_per_deg_per_h(1.25);
  v1::SetScaleFactorResponse set_response;
  ASSERT_TRUE(SetScaleFactor(set, &set_response).ok());
  EXPECT_EQ(set_response.event().from_hz_per_deg_per_h(), 2.0);
  EXPECT_EQ(set_response.event().to_hz_per_deg_per_h(), 1.25);
  EXPECT_EQ(GetScaleFactor(serial).history_size(), 2);
  EvaluateCall again = Evaluate(*compensation_, EvaluateRequests(Header(serial), batches));
  ASSERT_TRUE(again.status.ok());
  EXPECT_EQ(again.response.overall().scale_factor_hz_per_deg_per_h(), 1.25);

  grpc::ClientContext context;
  v1::ExportModelRequest export_request;
  export_request.set_serial(serial);
  v1::ExportModelResponse exported;
  ASSERT_TRUE(registry_->ExportModel(&context, export_request, &exported).ok());
  GYRO_ASSERT_OK_AND_ASSIGN(ExportedModel file, DecodeExportFile(exported.file()));
  ASSERT_TRUE(file.scale_factor_hz_per_deg_per_h.has_value());
  EXPECT_EQ(*file.scale_factor_hz_per_deg_per_h, 1.25);

  // Cleared: 0 everywhere.
  v1::SetScaleFactorRequest clear;
  clear.set_serial(serial);
  clear.set_clear(true);
  ASSERT_TRUE(SetScaleFactor(clear, &set_response).ok());
  EXPECT_EQ(GetScaleFactor(serial).hz_per_deg_per_h(), 0.0);
  CompensateCall cleared = Compensate(*compensation_, CompensateRequests(Header(serial), batches));
  ASSERT_TRUE(cleared.status.ok());
  EXPECT_EQ(cleared.opened.scale_factor_hz_per_deg_per_h(), 0.0);

  // Importing the file brings its scale factor back.
  grpc::ClientContext import_context;
  v1::ImportModelRequest import_request;
  import_request.set_serial(serial);
  import_request.set_file(exported.file());
  v1::ImportModelResponse imported;
  ASSERT_TRUE(registry_->ImportModel(&import_context, import_request, &imported).ok());
  EXPECT_EQ(GetScaleFactor(serial).hz_per_deg_per_h(), 1.25);
}

TEST_F(ScaleFactorServerTest, BadRequestsAreRefused) {
  const std::string serial = "GYRO-SF-02";
  v1::SetScaleFactorRequest unknown;
  unknown.set_serial(serial);
  unknown.set_hz_per_deg_per_h(2.0);
  v1::SetScaleFactorResponse response;
  EXPECT_EQ(SetScaleFactor(unknown, &response).error_code(), grpc::StatusCode::NOT_FOUND);

  v1::TrainSpec twice = LinearSpec(serial);
  twice.set_scale_factor_hz_per_deg_per_h(2.0);
  twice.set_arcsec_per_pulse(0.5);
  const std::vector<v1::SampleBatch> batches = RecordsToBatches(SimRecords(serial, 2, 3), 600);
  TrainCall refused = Train(*compensation_, twice, batches);
  EXPECT_EQ(refused.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(refused.status.error_message(), HasSubstr("scale factor given twice"));
  v1::TrainSpec negative = LinearSpec(serial);
  negative.set_scale_factor_hz_per_deg_per_h(-2.0);
  EXPECT_EQ(Train(*compensation_, negative, batches).status.error_code(),
            grpc::StatusCode::INVALID_ARGUMENT);

  ASSERT_TRUE(Train(*compensation_, LinearSpec(serial), batches).status.ok());
  EXPECT_EQ(GetScaleFactor(serial).hz_per_deg_per_h(), 0.0);
  for (const auto& fill : std::vector<std::function<void(v1::SetScaleFactorRequest*)>>{
           [](v1::SetScaleFactorRequest*) {},  // nothing given
           [](v1::SetScaleFactorRequest* r) {
             r->set_hz_per_deg_per_h(2.0);
             r->set_arcsec_per_pulse(0.5);
           },
           [](v1::SetScaleFactorRequest* r) {
             r->set_clear(true);
             r->set_hz_per_deg_per_h(2.0);
           },
           [](v1::SetScaleFactorRequest* r) { r->set_arcsec_per_pulse(-0.5); },
       }) {
    v1::SetScaleFactorRequest request;
    request.set_serial(serial);
    fill(&request);
    EXPECT_EQ(SetScaleFactor(request, &response).error_code(), grpc::StatusCode::INVALID_ARGUMENT)
        << request.ShortDebugString();
  }
  EXPECT_EQ(GetScaleFactor(serial).history_size(), 0);
}

}  // namespace
}  // namespace gyrocomp::testing
