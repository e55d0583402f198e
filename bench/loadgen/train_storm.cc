#include "bench/loadgen/train_storm.h"

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include "bench/loadgen/sim_data.h"
#include "gyrocomp/v1/compensation.grpc.pb.h"

namespace gyrocomp::loadgen {
namespace {

using Clock = std::chrono::steady_clock;

// Samples per batch message of a training upload.
constexpr int kUploadBatch = 1000;

grpc::Status TrainCall(const LoadOptions& options, v1::Compensation::Stub& stub,
                       const std::string& recipe, const std::vector<v1::SampleBatch>& batches,
                       int seed, const std::string& set_alias = "") {
  grpc::ClientContext context;
  Authorize(options, context);
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::minutes(10));
  auto stream = stub.Train(&context);
  v1::TrainRequest request;
  v1::TrainSpec* spec = request.mutable_spec();
  spec->set_serial(options.serial);
  spec->set_recipe(recipe);
  spec->set_station_id("loadgen");
  spec->set_set_alias(set_alias);
  (*spec->mutable_recipe_options())["seed"] = std::to_string(seed);
  bool ok = stream->Write(request);
  for (std::size_t i = 0; ok && i < batches.size(); ++i) {
    *request.mutable_batch() = batches[i];
    ok = stream->Write(request);
  }
  stream->WritesDone();
  v1::TrainResponse response;
  while (stream->Read(&response)) {
  }
  return stream->Finish();
}

}  // namespace

std::int64_t TrainStormReport::errors() const {
  std::int64_t n = 0;
  for (const auto& [code, count] : errors_by_code) n += count;
  return n;
}

TrainStormReport RunTrainStorm(const LoadOptions& options) {
  const SimData data = SimData::Make(options.serial, options.records, options.record_s, 1);
  const std::vector<v1::SampleBatch> batches = data.Batches(kUploadBatch);
  const std::vector<std::shared_ptr<grpc::Channel>> channels = MakeChannels(options);
  const Clock::time_point start = Clock::now();
  const Clock::time_point stop_starting =
      start + std::chrono::duration_cast<Clock::duration>(
                  std::chrono::duration<double>(options.duration_s));
  std::atomic<int> next{0};
  std::mutex mu;
  TrainStormReport report;
  std::vector<double> latencies;
  std::vector<std::thread> threads;
  for (int t = 0; t < options.concurrency; ++t) {
    threads.emplace_back([&, t] {
      auto stub =
          v1::Compensation::NewStub(channels[static_cast<std::size_t>(t) % channels.size()]);
      for (int i = next++; i < options.trainings && Clock::now() < stop_starting; i = next++) {
        const Clock::time_point begin = Clock::now();
        const grpc::Status status = TrainCall(options, *stub, options.recipe, batches, i + 1);
        const double latency_s = std::chrono::duration<double>(Clock::now() - begin).count();
        std::lock_guard<std::mutex> lock(mu);
        ++report.trainings;
        if (status.ok()) {
          ++report.stored;
          latencies.push_back(latency_s);
        } else if (status.error_code() == grpc::StatusCode::RESOURCE_EXHAUSTED) {
          ++report.refused;
        } else {
          ++report.errors_by_code[StatusCodeName(status.error_code())];
        }
      }
    });
  }
  for (std::thread& t : threads) t.join();
  report.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  report.trainings_per_s = static_cast<double>(report.stored) / report.elapsed_s;
  report.call_latency = Summarize(latencies);
  return report;
}

grpc::Status TrainOnce(const LoadOptions& options) {
  const SimData data = SimData::Make(options.serial, 2, 600.0, 1);
  auto stub = v1::Compensation::NewStub(MakeChannels(options).front());
  return TrainCall(options, *stub, "linear", data.Batches(kUploadBatch), 1, "production");
}

}  // namespace gyrocomp::loadgen
