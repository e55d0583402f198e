// Each kind of bad input against the real server over TCP loopback: the
// specific status code, a message naming record and sample, nothing
// written, and the server keeps serving a stream that was open meanwhile.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/server/test_server.h"

namespace gyrocomp::testing {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

class BadInputTest : public ::testing::Test {
 protected:
  static constexpr char kSerial[] = "GYRO-BAD-01";

  void SetUp() override {
    ServerOptions options = TestOptions(dir_);
    options.engine.limits.max_batch_samples = 1000;
    options.max_message_bytes = 256 * 1024;
    server_ = std::make_unique<TestServer>(options);
    ASSERT_TRUE(server_->ok()) << server_->start_status();
    compensation_ = v1::Compensation::NewStub(server_->Channel());
    registry_ = v1::Registry::NewStub(server_->Channel());
    data_ = SimRecords(kSerial, 2, 21);
    TrainCall trained = Train(*compensation_, LinearSpec(kSerial), RecordsToBatches(data_, 500));
    ASSERT_TRUE(trained.status.ok()) << trained.status.error_message();

    // A stream that stays open through every bad call of the test.
    open_stream_ = compensation_->Compensate(&open_context_);
    v1::CompensateRequest header;
    *header.mutable_header() = Header(kSerial, 1);
    ASSERT_TRUE(open_stream_->Write(header));
    v1::CompensateResponse opened;
    ASSERT_TRUE(open_stream_->Read(&opened));
    good_batches_ = RecordsToBatches({data_[0]}, 100);
    SendGoodBatch();
  }

  void TearDown() override {
    // The open stream still works after the bad calls.
    SendGoodBatch();
    open_stream_->WritesDone();
    EXPECT_TRUE(open_stream_->Finish().ok());
    // And nothing but version 1 was ever written.
    EXPECT_EQ(NumVersions(kSerial), 1);
    EXPECT_EQ(NumGyros(), 1 + extra_gyros_);
  }

  void SendGoodBatch() {
    v1::CompensateRequest request;
    *request.mutable_batch() = good_batches_[next_good_++];
    ASSERT_TRUE(open_stream_->Write(request));
    v1::CompensateResponse response;
    ASSERT_TRUE(open_stream_->Read(&response));
    EXPECT_EQ(response.batch().compensated_bias_hz_size(), request.batch().t_s_size());
  }

  int NumVersions(const std::string& serial) {
    grpc::ClientContext context;
    v1::ListModelsRequest request;
    request.set_serial(serial);
    v1::ListModelsResponse response;
    const grpc::Status status = registry_->ListModels(&context, request, &response);
    if (status.error_code() == grpc::StatusCode::NOT_FOUND) return 0;
    EXPECT_TRUE(status.ok()) << status.error_message();
    return response.models_size();
  }

  int NumGyros() {
    grpc::ClientContext context;
    v1::ListGyrosResponse response;
    EXPECT_TRUE(registry_->ListGyros(&context, v1::ListGyrosRequest(), &response).ok());
    return response.gyros_size();
  }

  // Training on `batches` must fail with `code` and a message matching m.
  template <typename Matcher>
  void ExpectTrainFails(const v1::TrainSpec& spec, const std::vector<v1::SampleBatch>& batches,
                        grpc::StatusCode code, Matcher m) {
    TrainCall call = Train(*compensation_, spec, batches);
    EXPECT_EQ(call.status.error_code(), code) << call.status.error_message();
    EXPECT_THAT(call.status.error_message(), m);
    EXPECT_FALSE(call.has_result);
  }
  template <typename Matcher>
  void ExpectCompensateFails(const std::vector<v1::SampleBatch>& batches, grpc::StatusCode code,
                             Matcher m) {
    CompensateCall call =
        Compensate(*compensation_, CompensateRequests(Header(kSerial, 1), batches));
    EXPECT_EQ(call.status.error_code(), code) << call.status.error_message();
    EXPECT_THAT(call.status.error_message(), m);
  }

  std::vector<v1::SampleBatch> Batches(int batch_size = 200) {
    return RecordsToBatches(data_, batch_size);
  }

  TempDir dir_;
  std::unique_ptr<TestServer> server_;
  std::unique_ptr<v1::Compensation::Stub> compensation_;
  std::unique_ptr<v1::Registry::Stub> registry_;
  std::vector<Record> data_;
  grpc::ClientContext open_context_;
  std::unique_ptr<grpc::ClientReaderWriter<v1::CompensateRequest, v1::CompensateResponse>>
      open_stream_;
  std::vector<v1::SampleBatch> good_batches_;
  std::size_t next_good_ = 0;
  int extra_gyros_ = 0;
};

TEST_F(BadInputTest, NanInTrainingData) {
  std::vector<v1::SampleBatch> batches = Batches();
  batches[4].set_bias_hz(17, std::nan(""));  // record 1, sample 217
  ASSERT_EQ(batches[4].record_index(), 1u);
  ExpectTrainFails(
      LinearSpec(kSerial), batches, grpc::StatusCode::INVALID_ARGUMENT,
      AllOf(HasSubstr("record 1"), HasSubstr("sample 217"), HasSubstr("bias_hz is NaN")));
}

TEST_F(BadInputTest, InfInCompensateData) {
  std::vector<v1::SampleBatch> batches = Batches();
  batches[1].set_intensity_v(3, std::numeric_limits<double>::infinity());
  ExpectCompensateFails(
      batches, grpc::StatusCode::INVALID_ARGUMENT,
      AllOf(HasSubstr("record 0"), HasSubstr("sample 203"), HasSubstr("intensity_v is infinite")));
}

TEST_F(BadInputTest, NonIncreasingTimeWithinAndAcrossBatches) {
  std::vector<v1::SampleBatch> within = Batches();
  within[0].set_t_s(10, within[0].t_s(9));
  ExpectTrainFails(
      LinearSpec(kSerial), within, grpc::StatusCode::INVALID_ARGUMENT,
      AllOf(HasSubstr("record 0"), HasSubstr("sample 10"), HasSubstr("does not increase")));
  std::vector<v1::SampleBatch> across = Batches();
  across[1].set_t_s(0, across[0].t_s(199) - 0.5);  // record 0, sample 200
  ExpectCompensateFails(across, grpc::StatusCode::INVALID_ARGUMENT,
                        AllOf(HasSubstr("record 0"), HasSubstr("sample 200"), HasSubstr("t_s")));
}

TEST_F(BadInputTest, ColumnsOfDifferentLengths) {
  std::vector<v1::SampleBatch> batches = Batches();
  batches[2].mutable_intensity_v()->RemoveLast();
  ExpectTrainFails(LinearSpec(kSerial), batches, grpc::StatusCode::INVALID_ARGUMENT,
                   AllOf(HasSubstr("record 0"), HasSubstr("sample 400"),
                         HasSubstr("intensity_v has 199 values but t_s has 200")));
  std::vector<v1::SampleBatch> optional = Batches();
  optional[0].add_temperature_c(20.0);
  ExpectCompensateFails(optional, grpc::StatusCode::INVALID_ARGUMENT, HasSubstr("temperature_c"));
}

TEST_F(BadInputTest, EmptyRecord) {
  std::vector<v1::SampleBatch> batches = Batches();
  v1::SampleBatch empty;
  empty.set_record_index(2);
  batches.push_back(empty);
  ExpectTrainFails(LinearSpec(kSerial), batches, grpc::StatusCode::INVALID_ARGUMENT,
                   AllOf(HasSubstr("record 2"), HasSubstr("empty record")));
}

TEST_F(BadInputTest, RecordIndexThatSkips) {
  std::vector<v1::SampleBatch> batches = Batches();
  batches.back().set_record_index(5);
  ExpectCompensateFails(batches, grpc::StatusCode::INVALID_ARGUMENT, HasSubstr("record_index 5"));
}

TEST_F(BadInputTest, NoHeaderAndDataBeforeHeader) {
  // A stream with nothing in it.
  ExpectTrainFails(LinearSpec(kSerial), {}, grpc::StatusCode::INVALID_ARGUMENT,
                   HasSubstr("no records"));
  TrainCall no_spec = Train(*compensation_, LinearSpec(kSerial), {}, "", /*send_spec=*/false);
  EXPECT_EQ(no_spec.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(no_spec.status.error_message(), HasSubstr("without a spec"));
  TrainCall data_first = Train(*compensation_, LinearSpec(kSerial), Batches(), "", false);
  EXPECT_EQ(data_first.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(data_first.status.error_message(), HasSubstr("before the spec"));

  std::vector<v1::CompensateRequest> batches_only;
  for (const v1::SampleBatch& b : Batches()) *batches_only.emplace_back().mutable_batch() = b;
  CompensateCall c = Compensate(*compensation_, batches_only);
  EXPECT_EQ(c.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(c.status.error_message(), HasSubstr("before the header"));
  CompensateCall nothing = Compensate(*compensation_, {});
  EXPECT_EQ(nothing.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(nothing.status.error_message(), HasSubstr("without a header"));

  std::vector<v1::EvaluateRequest> eval_batches;
  for (const v1::SampleBatch& b : Batches()) *eval_batches.emplace_back().mutable_batch() = b;
  EvaluateCall e = Evaluate(*compensation_, eval_batches);
  EXPECT_EQ(e.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(e.status.error_message(), HasSubstr("before the header"));
}

TEST_F(BadInputTest, SecondHeader) {
  std::vector<v1::CompensateRequest> requests = CompensateRequests(Header(kSerial, 1), Batches());
  requests.insert(requests.begin() + 2, requests.front());
  CompensateCall c = Compensate(*compensation_, requests);
  EXPECT_EQ(c.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(c.status.error_message(), HasSubstr("second header"));
  EXPECT_EQ(c.batches.size(), 1u);  // the batch before it was answered

  std::vector<v1::TrainRequest> train(2);
  *train[0].mutable_spec() = LinearSpec(kSerial);
  *train[1].mutable_spec() = LinearSpec(kSerial);
  TrainCall t = Train(*compensation_, train);
  EXPECT_EQ(t.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(t.status.error_message(), HasSubstr("second spec"));
}

TEST_F(BadInputTest, BatchOverTheSampleAndMessageLimits) {
  // 1001 samples > max_batch_samples 1000.
  std::vector<v1::SampleBatch> big = RecordsToBatches({SimRecords(kSerial, 1, 3, 1200)[0]}, 1001);
  ExpectCompensateFails(big, grpc::StatusCode::RESOURCE_EXHAUSTED,
                        AllOf(HasSubstr("record 0"), HasSubstr("1001 samples"), HasSubstr("1000")));
  ExpectTrainFails(LinearSpec(kSerial), big, grpc::StatusCode::RESOURCE_EXHAUSTED,
                   HasSubstr("samples per batch"));
  // A message over max_message_bytes (256 KiB) is refused by gRPC itself.
  v1::SampleBatch huge;
  for (int i = 0; i < 20000; ++i) {
    huge.add_t_s(i);
    huge.add_bias_hz(0.0);
    huge.add_intensity_v(1.0);
  }
  ExpectCompensateFails({huge}, grpc::StatusCode::RESOURCE_EXHAUSTED, HasSubstr("larger than max"));
}

// The first batch cut to its first n samples, every channel.
v1::SampleBatch FirstSamples(v1::SampleBatch batch, int n) {
  for (auto* channel : {batch.mutable_t_s(), batch.mutable_bias_hz(), batch.mutable_intensity_v(),
                        batch.mutable_temperature_c(), batch.mutable_current_ma()}) {
    if (channel->size() > n) channel->Truncate(n);
  }
  return batch;
}

TEST_F(BadInputTest, TooFewSamplesToTrain) {
  const v1::SampleBatch tiny = FirstSamples(Batches()[0], 2);
  ExpectTrainFails(LinearSpec(kSerial), {tiny}, grpc::StatusCode::INVALID_ARGUMENT,
                   AllOf(HasSubstr("record 0"), HasSubstr("2 samples")));
  const v1::SampleBatch few = FirstSamples(Batches()[0], 12);
  TrainCall call = Train(*compensation_, LinearSpec(kSerial), {few});
  EXPECT_EQ(call.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT)
      << call.status.error_message();
}

TEST_F(BadInputTest, UnknownSerialVersionAliasAndRecipe) {
  CompensateCall serial =
      Compensate(*compensation_, CompensateRequests(Header("NO-SUCH-GYRO"), {}));
  EXPECT_EQ(serial.status.error_code(), grpc::StatusCode::NOT_FOUND);
  CompensateCall version = Compensate(*compensation_, CompensateRequests(Header(kSerial, 42), {}));
  EXPECT_EQ(version.status.error_code(), grpc::StatusCode::NOT_FOUND);
  v1::StreamHeader alias = Header(kSerial);
  alias.mutable_selector()->set_alias("nightly");
  EvaluateCall e = Evaluate(*compensation_, EvaluateRequests(alias, Batches()));
  EXPECT_EQ(e.status.error_code(), grpc::StatusCode::NOT_FOUND);

  v1::TrainSpec recipe = LinearSpec(kSerial);
  recipe.set_recipe("no-such-recipe");
  ExpectTrainFails(recipe, Batches(), grpc::StatusCode::NOT_FOUND, HasSubstr("no-such-recipe"));
  v1::TrainSpec option = LinearSpec(kSerial);
  (*option.mutable_recipe_options())["max_epochs"] = "-3";
  ExpectTrainFails(option, Batches(), grpc::StatusCode::INVALID_ARGUMENT, HasSubstr("max_epochs"));
  v1::TrainSpec parent = LinearSpec(kSerial);
  parent.set_parent_version(9);
  ExpectTrainFails(parent, Batches(), grpc::StatusCode::NOT_FOUND, HasSubstr("9"));
}

TEST_F(BadInputTest, BadSerials) {
  ExpectTrainFails(LinearSpec("GYRO\x01"
                              "BAD"),
                   Batches(), grpc::StatusCode::INVALID_ARGUMENT, HasSubstr("serial"));
  ExpectTrainFails(LinearSpec(std::string(65, 'S')), Batches(), grpc::StatusCode::INVALID_ARGUMENT,
                   HasSubstr("65 bytes"));
  ExpectTrainFails(LinearSpec(""), Batches(), grpc::StatusCode::INVALID_ARGUMENT,
                   HasSubstr("serial is empty"));
  CompensateCall c =
      Compensate(*compensation_, CompensateRequests(Header("GYRO\nINJECT"), Batches()));
  EXPECT_EQ(c.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
}

TEST_F(BadInputTest, SqlMetacharactersAreStoredVerbatim) {
  const std::string serial = "GYRO';DROP/**/TABLE/**/models;--";
  const std::string notes = "x'); DELETE FROM versions; -- \"quoted\" ; DROP TABLE aliases;";
  v1::TrainSpec spec = LinearSpec(serial);
  spec.set_notes(notes);
  spec.set_station_id("st';--");
  TrainCall call = Train(*compensation_, spec, RecordsToBatches(SimRecords(serial, 2, 4), 600));
  ASSERT_TRUE(call.status.ok()) << call.status.error_message();
  extra_gyros_ = 1;
  EXPECT_EQ(call.result.serial(), serial);

  grpc::ClientContext context;
  v1::GetModelRequest get;
  get.set_serial(serial);
  get.mutable_selector()->set_latest(true);
  v1::GetModelResponse got;
  ASSERT_TRUE(registry_->GetModel(&context, get, &got).ok());
  EXPECT_EQ(got.info().serial(), serial);
  EXPECT_EQ(got.info().notes(), notes);
  EXPECT_EQ(got.info().station(), "st';--");

  // Aliases are names, not text: metacharacters are refused.
  grpc::ClientContext alias_context;
  v1::SetAliasRequest alias;
  alias.set_serial(serial);
  alias.set_alias("prod';DROP TABLE aliases;--");
  alias.set_version(1);
  v1::SetAliasResponse alias_response;
  EXPECT_EQ(registry_->SetAlias(&alias_context, alias, &alias_response).error_code(),
            grpc::StatusCode::INVALID_ARGUMENT);
  v1::TrainSpec bad_alias = LinearSpec(kSerial);
  bad_alias.set_set_alias("x' OR '1'='1");
  ExpectTrainFails(bad_alias, Batches(), grpc::StatusCode::INVALID_ARGUMENT, HasSubstr("alias"));
}

TEST_F(BadInputTest, CorruptImportFile) {
  grpc::ClientContext context;
  v1::ExportModelRequest request;
  request.set_serial(kSerial);
  request.mutable_selector()->set_version(1);
  v1::ExportModelResponse exported;
  ASSERT_TRUE(registry_->ExportModel(&context, request, &exported).ok());

  std::string corrupt = exported.file();
  corrupt[corrupt.size() / 2] ^= 0x20;
  grpc::ClientContext import_context;
  v1::ImportModelRequest import;
  import.set_serial(kSerial);
  import.set_file(corrupt);
  v1::ImportModelResponse imported;
  const grpc::Status status = registry_->ImportModel(&import_context, import, &imported);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::DATA_LOSS);
  EXPECT_THAT(status.error_message(), HasSubstr("checksum"));

  grpc::ClientContext truncated_context;
  import.set_file(exported.file().substr(0, 40));
  EXPECT_EQ(registry_->ImportModel(&truncated_context, import, &imported).error_code(),
            grpc::StatusCode::DATA_LOSS);

  grpc::ClientContext wrong_context;
  import.set_file(exported.file());
  import.set_serial("GYRO-OTHER");
  const grpc::Status wrong = registry_->ImportModel(&wrong_context, import, &imported);
  EXPECT_EQ(wrong.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(wrong.error_message(), HasSubstr("GYRO-OTHER"));
}

}  // namespace
}  // namespace gyrocomp::testing
