// Many trainings and compensation streams at once against one server.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <thread>

#include "core/live/live_score.h"
#include "core/model/compensator.h"
#include "core/model/model_codec.h"
#include "tests/server/test_server.h"

namespace gyrocomp::testing {
namespace {

TEST(ConcurrencyTest, EightTrainingsAndThirtyTwoCompensateStreams) {
  TempDir dir;
  ServerOptions options = TestOptions(dir);
  options.engine.training_threads = 2;
  options.engine.training_queue = 16;
  TestServer server(options);
  ASSERT_TRUE(server.ok()) << server.start_status();
  auto channel = server.Channel();
  auto compensation = v1::Compensation::NewStub(channel);
  auto registry = v1::Registry::NewStub(channel);

  // Two gyros with a production model each, for the compensate streams.
  const std::vector<std::string> served = {"GYRO-CC-A", "GYRO-CC-B"};
  std::vector<std::vector<Record>> served_data;
  for (const std::string& serial : served) {
    served_data.push_back(SimRecords(serial, 2, 7));
    v1::TrainSpec spec = LinearSpec(serial);
    spec.set_set_alias("production");
    ASSERT_TRUE(Train(*compensation, spec, RecordsToBatches(served_data.back(), 600)).status.ok());
  }
  std::vector<Model> served_models;
  for (const std::string& serial : served) {
    grpc::ClientContext context;
    v1::GetModelRequest request;
    request.set_serial(serial);
    request.set_include_model(true);
    v1::GetModelResponse response;
    ASSERT_TRUE(registry->GetModel(&context, request, &response).ok());
    served_models.push_back(*DecodeModel(response.model()));
  }

  // 8 trainings: 4 serials x 2 trainings each, so versions 1 and 2 of each
  // come from racing calls.
  const std::vector<std::string> trained = {"GYRO-CT-1", "GYRO-CT-2", "GYRO-CT-3", "GYRO-CT-4"};
  std::vector<std::vector<v1::SampleBatch>> train_batches;
  for (const std::string& serial : trained)
    train_batches.push_back(RecordsToBatches(SimRecords(serial, 2, 3), 200));
  std::vector<TrainCall> train_calls(8);
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([&, t] {
      const std::size_t g = static_cast<std::size_t>(t) % trained.size();
      v1::TrainSpec spec = LinearSpec(trained[g]);
      spec.set_notes("training " + std::to_string(t));
      train_calls[static_cast<std::size_t>(t)] = Train(*compensation, spec, train_batches[g]);
    });
  }
  std::vector<CompensateCall> comp_calls(32);
  std::vector<std::vector<v1::SampleBatch>> served_batches;
  for (const auto& data : served_data) served_batches.push_back(RecordsToBatches({data[0]}, 50));
  for (int s = 0; s < 32; ++s) {
    threads.emplace_back([&, s] {
      const std::size_t g = static_cast<std::size_t>(s) % served.size();
      comp_calls[static_cast<std::size_t>(s)] =
          Compensate(*compensation, CompensateRequests(Header(served[g]), served_batches[g]));
    });
  }
  for (std::thread& t : threads) t.join();

  std::map<std::string, std::set<std::int64_t>> versions;
  for (const TrainCall& call : train_calls) {
    ASSERT_TRUE(call.status.ok()) << call.status.error_message();
    versions[call.result.serial()].insert(call.result.version());
  }
  for (const std::string& serial : trained) {
    EXPECT_EQ(versions[serial], (std::set<std::int64_t>{1, 2})) << serial;
  }
  for (std::size_t s = 0; s < comp_calls.size(); ++s) {
    const CompensateCall& call = comp_calls[s];
    ASSERT_TRUE(call.status.ok()) << call.status.error_message();
    EXPECT_EQ(call.opened.version(), 1);
    const std::size_t g = s % served.size();
    const Compensation expected = RunLive(served_models[g], served_data[g][0]).compensation;
    std::size_t i = 0;
    for (const v1::CompensatedBatch& b : call.batches) {
      for (double c : b.compensated_bias_hz()) {
        ASSERT_EQ(c, expected.compensated_bias_hz[i]) << "stream " << s << ", sample " << i;
        ++i;
      }
    }
    EXPECT_EQ(i, served_data[g][0].size());
  }
  // Every version stored is whole: it decodes and belongs to its serial.
  for (const std::string& serial : trained) {
    for (std::int64_t v : {1, 2}) {
      grpc::ClientContext context;
      v1::GetModelRequest request;
      request.set_serial(serial);
      request.mutable_selector()->set_version(v);
      request.set_include_model(true);
      v1::GetModelResponse response;
      ASSERT_TRUE(registry->GetModel(&context, request, &response).ok());
      absl::StatusOr<Model> model = DecodeModel(response.model());
      ASSERT_TRUE(model.ok()) << model.status();
      EXPECT_EQ(model->serial, serial);
    }
  }
}

TEST(ConcurrencyTest, FullTrainingQueueIsResourceExhausted) {
  TempDir dir;
  ServerOptions options = TestOptions(dir);
  options.engine.training_threads = 1;
  options.engine.training_queue = 1;
  TestServer server(options);
  ASSERT_TRUE(server.ok()) << server.start_status();
  auto compensation = v1::Compensation::NewStub(server.Channel());
  const std::vector<v1::SampleBatch> batches = RecordsToBatches(SimRecords("GYRO-Q", 2, 1), 600);
  // A slow recipe keeps the single worker busy; with one queue slot, of 4
  // calls at once at least one must be refused. Cancelled when done.
  const v1::TrainSpec slow = SlowSpec("GYRO-Q");
  std::vector<std::unique_ptr<grpc::ClientContext>> contexts;
  std::vector<grpc::Status> statuses(4);
  std::vector<std::thread> threads;
  std::atomic<int> refused{0};
  for (int i = 0; i < 4; ++i) contexts.push_back(std::make_unique<grpc::ClientContext>());
  for (int i = 0; i < 4; ++i) {
    threads.emplace_back([&, i] {
      auto stream = compensation->Train(contexts[static_cast<std::size_t>(i)].get());
      v1::TrainRequest r;
      *r.mutable_spec() = slow;
      stream->Write(r);
      for (const v1::SampleBatch& b : batches) {
        *r.mutable_batch() = b;
        stream->Write(r);
      }
      stream->WritesDone();
      v1::TrainResponse response;
      while (stream->Read(&response)) {
      }
      statuses[static_cast<std::size_t>(i)] = stream->Finish();
      if (statuses[static_cast<std::size_t>(i)].error_code() ==
          grpc::StatusCode::RESOURCE_EXHAUSTED) {
        EXPECT_THAT(statuses[static_cast<std::size_t>(i)].error_message(),
                    ::testing::AllOf(::testing::HasSubstr("training queue is full"),
                                     ::testing::HasSubstr("training-queue = 1")));
        if (++refused == 2) {
          // Two of four refused: the other two hold the worker and the
          // slot. Stop them.
          for (auto& c : contexts) c->TryCancel();
        }
      }
    });
  }
  for (std::thread& t : threads) t.join();
  // Two are refused when the worker has taken the first job off the queue
  // before the others arrive; on a loaded machine the first job can still
  // sit in the queue's one slot, and then three are refused. Never fewer
  // than two, and at least one call held a place until it was cancelled.
  EXPECT_GE(refused.load(), 2);
  EXPECT_LE(refused.load(), 3);
  int cancelled = 0;
  for (const grpc::Status& s : statuses) {
    EXPECT_TRUE(s.error_code() == grpc::StatusCode::RESOURCE_EXHAUSTED ||
                s.error_code() == grpc::StatusCode::CANCELLED)
        << s.error_message();
    if (s.error_code() == grpc::StatusCode::CANCELLED) ++cancelled;
  }
  EXPECT_GE(cancelled, 1);
}

}  // namespace
}  // namespace gyrocomp::testing
