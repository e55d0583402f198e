// The per-client stream limit over TCP loopback: concurrent clients on
// their own connections, the refusal (RESOURCE_EXHAUSTED naming the client
// and the limit) for the stream over the limit, others unaffected, and the
// slot back when a stream ends normally or is cancelled. A client that
// disconnects outright: tests/reliability/stream_limit_disconnect_test.cc.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "tests/server/test_server.h"

namespace gyrocomp::testing {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

using CompensateStream = grpc::ClientReaderWriter<v1::CompensateRequest, v1::CompensateResponse>;

constexpr char kSerial[] = "GYRO-LIM";
constexpr char kTokenA[] = "station-a-token-0123456789";
constexpr char kTokenB[] = "station-b-token-0123456789";

// A channel of its own: one more TCP connection.
std::shared_ptr<grpc::Channel> OwnChannel(const TestServer& server) {
  static std::atomic<int> next{0};
  grpc::ChannelArguments args;
  args.SetInt("gyrocomp.test.connection", next++);
  return grpc::CreateCustomChannel(server.address(), grpc::InsecureChannelCredentials(), args);
}

// One client's Compensate stream, opened (header sent, StreamOpened read)
// or refused (status set).
struct Client {
  std::shared_ptr<grpc::Channel> channel;
  std::unique_ptr<v1::Compensation::Stub> stub;
  grpc::ClientContext context;
  std::unique_ptr<CompensateStream> stream;
  bool opened = false;
  grpc::Status status;

  Client(const TestServer& server, const std::string& token) : channel(OwnChannel(server)) {
    stub = v1::Compensation::NewStub(channel);
    AddToken(context, token);
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
    stream = stub->Compensate(&context);
    v1::CompensateRequest header;
    *header.mutable_header() = Header(kSerial, 1);
    v1::CompensateResponse response;
    opened = stream->Write(header) && stream->Read(&response) && response.has_opened();
    if (!opened) status = stream->Finish();
  }

  // One batch, answered with as many samples.
  bool Compensates(const v1::SampleBatch& batch) {
    v1::CompensateRequest request;
    *request.mutable_batch() = batch;
    v1::CompensateResponse response;
    return stream->Write(request) && stream->Read(&response) && response.has_batch() &&
           response.batch().compensated_bias_hz_size() == batch.t_s_size();
  }

  grpc::Status Close() {
    stream->WritesDone();
    return stream->Finish();
  }
};

// Opens a stream as `token` until one opens or 20 s have passed (a
// cancelled stream's slot comes back once the server has seen the cancel).
std::unique_ptr<Client> OpenWhenFree(const TestServer& server, const std::string& token) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  for (;;) {
    auto client = std::make_unique<Client>(server, token);
    if (client->opened || std::chrono::steady_clock::now() > give_up) return client;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

class StreamLimitTest : public ::testing::Test {
 protected:
  void Start(bool with_tokens, std::int64_t limit) {
    ServerOptions options = TestOptions(dir_);
    options.max_streams_per_client = limit;
    if (with_tokens) {
      WriteTokensFile(dir_.File("tokens"),
                      std::string(kTokenA) + " station bench-a\n" + kTokenB + " station bench-b\n");
      options.tokens_path = dir_.File("tokens");
    }
    server_ = std::make_unique<TestServer>(options);
    ASSERT_TRUE(server_->ok()) << server_->start_status();
    compensation_ = v1::Compensation::NewStub(server_->Channel());
    batches_ = RecordsToBatches(SimRecords(kSerial, 1, 4), 100);
    TrainCall trained =
        Train(*compensation_, LinearSpec(kSerial), batches_, with_tokens ? kTokenA : "");
    ASSERT_TRUE(trained.status.ok()) << trained.status.error_message();
  }

  TempDir dir_;
  std::unique_ptr<TestServer> server_;
  std::unique_ptr<v1::Compensation::Stub> compensation_;
  std::vector<v1::SampleBatch> batches_;
};

TEST_F(StreamLimitTest, EachTokenHasItsOwnLimitAndTheStreamOverItIsRefused) {
  Start(/*with_tokens=*/true, /*limit=*/2);
  // Four clients at once: two of bench-a, two of bench-b, each on its own
  // connection. All four fit (the Train above gave its slot back).
  std::vector<std::unique_ptr<Client>> clients(4);
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i) {
    threads.emplace_back([&, i] {
      clients[static_cast<std::size_t>(i)] =
          std::make_unique<Client>(*server_, i < 2 ? kTokenA : kTokenB);
    });
  }
  for (std::thread& t : threads) t.join();
  for (const auto& c : clients) ASSERT_TRUE(c->opened) << c->status.error_message();

  // bench-a's third stream is refused, whatever its kind.
  Client third(*server_, kTokenA);
  EXPECT_FALSE(third.opened);
  EXPECT_EQ(third.status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_THAT(third.status.error_message(),
              AllOf(HasSubstr("token \"bench-a\""), HasSubstr("2 streams open"),
                    HasSubstr("max-streams-per-client = 2")));
  EXPECT_THAT(third.status.error_message(), ::testing::Not(HasSubstr(kTokenA)));
  auto other = v1::Compensation::NewStub(OwnChannel(*server_));
  TrainCall train = Train(*other, LinearSpec(kSerial), batches_, kTokenA);
  EXPECT_EQ(train.status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_THAT(train.status.error_message(), HasSubstr("max-streams-per-client = 2"));
  EvaluateCall evaluate = Evaluate(*other, EvaluateRequests(Header(kSerial, 1), batches_), kTokenA);
  EXPECT_EQ(evaluate.status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  // bench-b's third too, and the refusals named bench-b.
  Client b_third(*server_, kTokenB);
  EXPECT_EQ(b_third.status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_THAT(b_third.status.error_message(), HasSubstr("token \"bench-b\""));

  // The open streams were not disturbed by the refusals.
  for (const auto& c : clients) EXPECT_TRUE(c->Compensates(batches_[0]));

  // A stream that ends normally gives its slot back before its client sees
  // the status, so the next one opens at once.
  EXPECT_TRUE(clients[0]->Close().ok());
  Client next(*server_, kTokenA);
  ASSERT_TRUE(next.opened) << next.status.error_message();
  EXPECT_TRUE(next.Compensates(batches_[1]));

  // A stream its client cancels gives its slot back too.
  clients[1]->context.TryCancel();
  EXPECT_EQ(clients[1]->stream->Finish().error_code(), grpc::StatusCode::CANCELLED);
  std::unique_ptr<Client> after_cancel = OpenWhenFree(*server_, kTokenA);
  ASSERT_TRUE(after_cancel->opened) << after_cancel->status.error_message();
  EXPECT_TRUE(after_cancel->Compensates(batches_[1]));

  // bench-b's streams went on through all of it.
  EXPECT_TRUE(clients[2]->Compensates(batches_[2]));
  EXPECT_TRUE(clients[3]->Compensates(batches_[2]));
  EXPECT_TRUE(clients[2]->Close().ok());
  EXPECT_TRUE(clients[3]->Close().ok());
  EXPECT_TRUE(next.Close().ok());
  EXPECT_TRUE(after_cancel->Close().ok());
}

TEST_F(StreamLimitTest, WithoutTokensAClientIsItsAddress) {
  Start(/*with_tokens=*/false, /*limit=*/1);
  Client first(*server_, "");
  ASSERT_TRUE(first.opened) << first.status.error_message();
  // Another connection from the same host is the same client.
  Client second(*server_, "");
  EXPECT_EQ(second.status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_THAT(second.status.error_message(),
              AllOf(HasSubstr("peer ipv4:127.0.0.1"), HasSubstr("max-streams-per-client = 1")));
  EXPECT_TRUE(first.Compensates(batches_[0]));
  EXPECT_TRUE(first.Close().ok());
  Client third(*server_, "");
  EXPECT_TRUE(third.opened) << third.status.error_message();
  EXPECT_TRUE(third.Close().ok());
}

}  // namespace
}  // namespace gyrocomp::testing
