#include "bench/loadgen/compensate_load.h"

#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include "bench/loadgen/sim_data.h"
#include "gyrocomp/v1/compensation.grpc.pb.h"

namespace gyrocomp::loadgen {
namespace {

using Clock = std::chrono::steady_clock;

struct StreamResult {
  std::vector<double> latencies_s;
  std::int64_t batches = 0;
  std::int64_t samples = 0;
  std::int64_t mismatched = 0;
  grpc::Status status;
};

StreamResult RunStream(const LoadOptions& options, const std::shared_ptr<grpc::Channel>& channel,
                       const SimData& data, int stream_index, Clock::time_point deadline) {
  StreamResult result;
  auto stub = v1::Compensation::NewStub(channel);
  grpc::ClientContext context;
  Authorize(options, context);
  // A stream that hangs past the run's end is cut off.
  context.set_deadline(std::chrono::system_clock::now() +
                       std::chrono::duration_cast<std::chrono::system_clock::duration>(
                           deadline - Clock::now() + std::chrono::seconds(30)));
  auto stream = stub->Compensate(&context);
  v1::CompensateRequest request;
  request.mutable_header()->set_serial(options.serial);
  if (!options.shadow_alias.empty()) {
    request.mutable_header()->mutable_shadow()->set_alias(options.shadow_alias);
  }
  v1::CompensateResponse response;
  if (!stream->Write(request) || !stream->Read(&response) || !response.has_opened()) {
    stream->WritesDone();
    result.status = stream->Finish();
    if (result.status.ok()) result.status = grpc::Status(grpc::StatusCode::UNKNOWN, "no opened");
    return result;
  }
  // Each stream starts at its own place in the data.
  std::int64_t next_sample = static_cast<std::int64_t>(stream_index) * 7919;
  while (Clock::now() < deadline &&
         (options.max_batches == 0 || result.batches < options.max_batches)) {
    data.FillBatch(next_sample, options.batch_samples, request.mutable_batch());
    next_sample += options.batch_samples;
    const Clock::time_point sent = Clock::now();
    if (!stream->Write(request) || !stream->Read(&response)) break;
    result.latencies_s.push_back(std::chrono::duration<double>(Clock::now() - sent).count());
    ++result.batches;
    result.samples += options.batch_samples;
    if (!response.has_batch() ||
        response.batch().compensated_bias_hz_size() != options.batch_samples ||
        response.batch().t_s(0) != request.batch().t_s(0)) {
      ++result.mismatched;
    }
  }
  stream->WritesDone();
  result.status = stream->Finish();
  return result;
}

}  // namespace

std::int64_t CompensateReport::errors() const {
  std::int64_t n = mismatched_batches;
  for (const auto& [code, count] : errors_by_code) n += count;
  return n;
}

CompensateReport RunCompensateLoad(const LoadOptions& options) {
  const SimData data = SimData::Make(options.serial, 1, 3600.0, 1);
  const std::vector<std::shared_ptr<grpc::Channel>> channels = MakeChannels(options);
  std::vector<StreamResult> results(static_cast<std::size_t>(options.streams));
  const Clock::time_point start = Clock::now();
  const Clock::time_point deadline = start + std::chrono::duration_cast<Clock::duration>(
                                                 std::chrono::duration<double>(options.duration_s));
  {
    std::vector<std::thread> threads;
    for (int i = 0; i < options.streams; ++i) {
      threads.emplace_back([&, i] {
        results[static_cast<std::size_t>(i)] = RunStream(
            options, channels[static_cast<std::size_t>(i) % channels.size()], data, i, deadline);
      });
    }
    for (std::thread& t : threads) t.join();
  }
  CompensateReport report;
  report.streams = options.streams;
  report.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  std::vector<double> latencies;
  for (StreamResult& r : results) {
    report.batches += r.batches;
    report.samples += r.samples;
    report.mismatched_batches += r.mismatched;
    if (!r.status.ok()) {
      const std::string code = StatusCodeName(r.status.error_code());
      ++report.errors_by_code[code];
      report.first_error_message.try_emplace(code, r.status.error_message());
    }
    latencies.insert(latencies.end(), r.latencies_s.begin(), r.latencies_s.end());
  }
  report.samples_per_s = static_cast<double>(report.samples) / report.elapsed_s;
  report.batch_latency = Summarize(latencies);
  return report;
}

}  // namespace gyrocomp::loadgen
