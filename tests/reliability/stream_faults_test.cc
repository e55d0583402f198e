// Clients that misbehave mid-stream: one that disconnects after a few
// batches, one that keeps sending without ever reading its answers. Their
// server-side streams are freed once they go, and a well-behaved stream
// running beside them gets every answer.

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "tests/server/test_server.h"

namespace gyrocomp::testing {
namespace {

class StreamFaultsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    server_ = std::make_unique<TestServer>(TestOptions(dir_));
    ASSERT_TRUE(server_->ok()) << server_->start_status();
    stub_ = v1::Compensation::NewStub(server_->Channel());
    batches_ = RecordsToBatches(SimRecords("FAULT-1", 1, 8, 20000.0), 100);
    ASSERT_TRUE(
        Train(*stub_, LinearSpec("FAULT-1"), RecordsToBatches(SimRecords("FAULT-1", 2, 8), 300))
            .status.ok());
  }

  std::int64_t OpenCompensateStreams() const {
    return server_->server().metrics().open_streams(ServerMetrics::Stream::kCompensate);
  }
  // Waits (bounded) until no Compensate stream is open on the server.
  bool WaitForNoOpenStreams() const {
    for (int i = 0; i < 200 && OpenCompensateStreams() != 0; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
    return OpenCompensateStreams() == 0;
  }

  TempDir dir_;
  std::unique_ptr<TestServer> server_;
  std::unique_ptr<v1::Compensation::Stub> stub_;
  std::vector<v1::SampleBatch> batches_;
};

TEST_F(StreamFaultsTest, DisconnectAndStallFreeTheirStreamsAndSpareTheOthers) {
  // A good stream that runs through all batches in the background.
  std::atomic<bool> good_done{false};
  CompensateCall good;
  std::thread good_client([&] {
    good = Compensate(*stub_, CompensateRequests(Header("FAULT-1", 1), batches_));
    good_done = true;
  });

  // Disconnect: a few batches, then the client cancels mid-stream.
  {
    grpc::ClientContext context;
    auto stream = stub_->Compensate(&context);
    v1::CompensateRequest request;
    *request.mutable_header() = Header("FAULT-1", 1);
    ASSERT_TRUE(stream->Write(request));
    v1::CompensateResponse response;
    ASSERT_TRUE(stream->Read(&response));
    for (int i = 0; i < 5; ++i) {
      *request.mutable_batch() = batches_[static_cast<std::size_t>(i)];
      ASSERT_TRUE(stream->Write(request));
      ASSERT_TRUE(stream->Read(&response));
    }
    context.TryCancel();
    EXPECT_EQ(stream->Finish().error_code(), grpc::StatusCode::CANCELLED);
  }

  // Stall: writes batches and never reads, until flow control stops it
  // (or a bound), then goes away.
  {
    grpc::ClientContext context;
    auto stream = stub_->Compensate(&context);
    v1::CompensateRequest request;
    *request.mutable_header() = Header("FAULT-1", 1);
    ASSERT_TRUE(stream->Write(request));
    std::atomic<int> written{0};
    std::thread writer([&] {
      v1::CompensateRequest batch;
      for (std::size_t i = 0; i < batches_.size(); ++i) {
        *batch.mutable_batch() = batches_[i];
        if (!stream->Write(batch)) break;
        ++written;
      }
    });
    std::this_thread::sleep_for(std::chrono::seconds(1));
    EXPECT_GE(OpenCompensateStreams(), 1);
    context.TryCancel();  // unblocks a writer stuck on flow control
    writer.join();
    stream->Finish();
    EXPECT_GT(written.load(), 0);
  }

  good_client.join();
  ASSERT_TRUE(good_done);
  ASSERT_TRUE(good.status.ok()) << good.status.error_message();
  EXPECT_EQ(good.batches.size(), batches_.size());
  EXPECT_TRUE(WaitForNoOpenStreams()) << OpenCompensateStreams() << " streams still open";
}

TEST_F(StreamFaultsTest, ManyAbandonedStreamsAreAllFreed) {
  // 32 clients, each on its own connection, open a stream, send one batch
  // and cancel without reading its answer or half-closing.
  for (int i = 0; i < 32; ++i) {
    auto channel = server_->Channel();
    auto stub = v1::Compensation::NewStub(channel);
    auto context = std::make_unique<grpc::ClientContext>();
    auto stream = stub->Compensate(context.get());
    v1::CompensateRequest request;
    *request.mutable_header() = Header("FAULT-1", 1);
    ASSERT_TRUE(stream->Write(request));
    *request.mutable_batch() = batches_[0];
    ASSERT_TRUE(stream->Write(request));
    context->TryCancel();
    stream->Finish();
  }
  EXPECT_TRUE(WaitForNoOpenStreams()) << OpenCompensateStreams() << " streams still open";
  // The server still serves.
  EXPECT_TRUE(Compensate(*stub_, CompensateRequests(Header("FAULT-1", 1), batches_)).status.ok());
}

}  // namespace
}  // namespace gyrocomp::testing
