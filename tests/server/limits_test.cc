// Every limit against exhaustion, over TCP loopback, answered with
// RESOURCE_EXHAUSTED and a message that names it: message size (streams
// and unary calls), samples per batch, records per call, samples per call.
// The training queue: ConcurrencyTest.FullTrainingQueueIsResourceExhausted;
// streams per client: stream_limit_test.cc.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/server/test_server.h"

namespace gyrocomp::testing {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr char kSerial[] = "GYRO-LIMITS";
constexpr auto kExhausted = grpc::StatusCode::RESOURCE_EXHAUSTED;

// RESOURCE_EXHAUSTED with a message matching `message`.
template <typename Matcher>
void ExpectExhausted(const grpc::Status& status, Matcher message) {
  EXPECT_EQ(status.error_code(), kExhausted) << status.error_message();
  EXPECT_THAT(status.error_message(), message);
}

class LimitsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ServerOptions options = TestOptions(dir_);
    options.max_message_bytes = 64 * 1024;
    options.engine.limits.max_batch_samples = 500;
    options.engine.limits.max_records = 2;
    options.engine.limits.max_samples = 1000;
    server_ = std::make_unique<TestServer>(options);
    ASSERT_TRUE(server_->ok()) << server_->start_status();
    compensation_ = v1::Compensation::NewStub(server_->Channel());
    registry_ = v1::Registry::NewStub(server_->Channel());
    // Two records of 400 samples: within every limit.
    TrainCall trained = Train(*compensation_, LinearSpec(kSerial),
                              RecordsToBatches(SimRecords(kSerial, 2, 1, 400.0), 200));
    ASSERT_TRUE(trained.status.ok()) << trained.status.error_message();
  }

  TempDir dir_;
  std::unique_ptr<TestServer> server_;
  std::unique_ptr<v1::Compensation::Stub> compensation_;
  std::unique_ptr<v1::Registry::Stub> registry_;
};

TEST_F(LimitsTest, SamplesPerBatch) {
  const std::vector<v1::SampleBatch> big = RecordsToBatches(SimRecords(kSerial, 1, 2, 600.0), 501);
  TrainCall train = Train(*compensation_, LinearSpec(kSerial), big);
  ExpectExhausted(train.status, AllOf(HasSubstr("record 0"), HasSubstr("501 samples"),
                                      HasSubstr("limit of 500 samples per batch")));
  CompensateCall compensate =
      Compensate(*compensation_, CompensateRequests(Header(kSerial, 1), big));
  ExpectExhausted(compensate.status, HasSubstr("limit of 500 samples per batch"));
  EvaluateCall evaluate = Evaluate(*compensation_, EvaluateRequests(Header(kSerial, 1), big));
  ExpectExhausted(evaluate.status, HasSubstr("limit of 500 samples per batch"));
}

TEST_F(LimitsTest, RecordsPerCall) {
  // Three records of 100 samples: 300 samples, but one record too many.
  const std::vector<v1::SampleBatch> three =
      RecordsToBatches(SimRecords(kSerial, 3, 3, 100.0), 100);
  TrainCall train = Train(*compensation_, LinearSpec(kSerial), three);
  ExpectExhausted(train.status,
                  AllOf(HasSubstr("record 2"), HasSubstr("more than 2 records in one call")));
  EvaluateCall evaluate = Evaluate(*compensation_, EvaluateRequests(Header(kSerial, 1), three));
  ExpectExhausted(evaluate.status, HasSubstr("more than 2 records in one call"));
  CompensateCall compensate =
      Compensate(*compensation_, CompensateRequests(Header(kSerial, 1), three));
  ExpectExhausted(compensate.status, HasSubstr("more than 2 records in one call"));
  EXPECT_EQ(compensate.batches.size(), 2u);  // the first two records were answered
}

TEST_F(LimitsTest, SamplesPerCallForTrainAndEvaluateButNotCompensate) {
  // Two records of 600 samples: 1200 > 1000 samples in one call.
  const std::vector<v1::SampleBatch> long_call =
      RecordsToBatches(SimRecords(kSerial, 2, 4, 600.0), 300);
  TrainCall train = Train(*compensation_, LinearSpec(kSerial), long_call);
  ExpectExhausted(train.status,
                  AllOf(HasSubstr("record 1"), HasSubstr("more than 1000 samples in one call")));
  EvaluateCall evaluate = Evaluate(*compensation_, EvaluateRequests(Header(kSerial, 1), long_call));
  ExpectExhausted(evaluate.status, HasSubstr("more than 1000 samples in one call"));
  // A Compensate stream is long-lived: it may carry more.
  CompensateCall compensate =
      Compensate(*compensation_, CompensateRequests(Header(kSerial, 1), long_call));
  EXPECT_TRUE(compensate.status.ok()) << compensate.status.error_message();
  EXPECT_EQ(compensate.batches.size(), long_call.size());
}

TEST_F(LimitsTest, MessageSizeOnStreamsAndUnaryCalls) {
  // 3000 samples x 3 doubles = 72 KB > 64 KiB (and under the batch limit's
  // check, which never sees it: gRPC refuses the message first).
  v1::SampleBatch huge;
  for (int i = 0; i < 3000; ++i) {
    huge.add_t_s(i);
    huge.add_bias_hz(0.0);
    huge.add_intensity_v(1.0);
  }
  CompensateCall compensate =
      Compensate(*compensation_, CompensateRequests(Header(kSerial, 1), {huge}));
  ExpectExhausted(compensate.status, HasSubstr("larger than max"));
  TrainCall train = Train(*compensation_, LinearSpec(kSerial), {huge});
  ExpectExhausted(train.status, HasSubstr("larger than max"));

  grpc::ClientContext context;
  v1::ImportModelRequest request;
  request.set_serial(kSerial);
  request.set_file(std::string(70 * 1024, 'x'));
  v1::ImportModelResponse response;
  const grpc::Status import = registry_->ImportModel(&context, request, &response);
  ExpectExhausted(import, HasSubstr("larger than max"));
}

}  // namespace
}  // namespace gyrocomp::testing
