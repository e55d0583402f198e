#include "tests/server/test_server.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/model/model_codec.h"
#include "gtest/gtest.h"
#include "sim/fixtures/models.h"
#include "sim/simulator.h"
#include "spdlog/spdlog.h"

namespace gyrocomp::testing {

void WriteTokensFile(const std::string& path, const std::string& text) {
  { std::ofstream(path) << text; }
  std::filesystem::permissions(
      path, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
}

ServerOptions TestOptions(const TempDir& dir) {
  ServerOptions o;
  o.listen = "127.0.0.1:0";
  o.registry_path = dir.File("registry.db");
  o.shutdown_grace_s = 1.0;
  o.log_level = "warn";
  return o;
}

TestServer::TestServer(const ServerOptions& options) {
  spdlog::set_level(spdlog::level::warn);
  absl::StatusOr<std::unique_ptr<GyrocompServer>> server = GyrocompServer::Start(options);
  start_status_ = server.status();
  if (server.ok()) server_ = *std::move(server);
}

TestServer::~TestServer() {
  if (server_ != nullptr) server_->Shutdown(std::chrono::milliseconds(1000));
}

std::string TestServer::address() const { return "127.0.0.1:" + std::to_string(port()); }

std::shared_ptr<grpc::Channel> TestServer::Channel() const {
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(64 * 1024 * 1024);
  args.SetMaxSendMessageSize(64 * 1024 * 1024);
  return grpc::CreateCustomChannel(address(), grpc::InsecureChannelCredentials(), args);
}

std::int64_t PutRandomModel(ModelRegistry& registry, const std::string& serial, std::uint64_t seed,
                            double sample_period_s) {
  Model model = RandomModel({3}, 1, seed);
  model.serial = serial;
  model.sample_period_s = sample_period_s;
  NewModelVersion v;
  v.serial = serial;
  v.model_bytes = EncodeModel(model);
  v.recipe = "test";
  v.report_json = "{}";
  v.data_fingerprint = std::string(64, '0');
  absl::StatusOr<ModelVersionInfo> info = registry.PutVersion(v);
  EXPECT_TRUE(info.ok()) << info.status();
  return info.ok() ? info->version : 0;
}

std::vector<Record> SimRecords(const std::string& serial, int count, std::uint64_t seed,
                               double duration_s) {
  std::vector<Record> out;
  sim::SimOptions options;
  options.duration_s = duration_s;
  for (int k = 0; k < count; ++k) {
    absl::StatusOr<sim::SimulatedRecord> r = sim::Simulate(
        serial, sim::Scenario::kStartup, seed + static_cast<std::uint64_t>(k), options);
    EXPECT_TRUE(r.ok()) << r.status();
    if (!r.ok()) continue;
    r->record.name = serial + "-run" + std::to_string(k);
    out.push_back(std::move(r->record));
  }
  return out;
}

v1::TrainSpec LinearSpec(const std::string& serial) {
  v1::TrainSpec spec;
  spec.set_serial(serial);
  spec.set_recipe("linear");
  spec.set_station_id("bench-test");
  return spec;
}

v1::TrainSpec SlowSpec(const std::string& serial) {
  v1::TrainSpec spec = LinearSpec(serial);
  spec.set_recipe("paper");
  auto& options = *spec.mutable_recipe_options();
  options["max_epochs"] = "100000";
  options["max_fail"] = "100000";
  options["min_grad"] = "0";
  options["restarts"] = "50";
  return spec;
}

void AddToken(grpc::ClientContext& context, const std::string& token) {
  if (!token.empty()) context.AddMetadata("authorization", "Bearer " + token);
}

TrainCall Train(v1::Compensation::Stub& stub, const v1::TrainSpec& spec,
                const std::vector<v1::SampleBatch>& batches, const std::string& token,
                bool send_spec) {
  std::vector<v1::TrainRequest> requests;
  if (send_spec) *requests.emplace_back().mutable_spec() = spec;
  for (const v1::SampleBatch& b : batches) *requests.emplace_back().mutable_batch() = b;
  return Train(stub, requests, token);
}

TrainCall Train(v1::Compensation::Stub& stub, const std::vector<v1::TrainRequest>& requests,
                const std::string& token) {
  TrainCall call;
  grpc::ClientContext context;
  AddToken(context, token);
  auto stream = stub.Train(&context);
  for (const v1::TrainRequest& r : requests) {
    if (!stream->Write(r)) break;
  }
  stream->WritesDone();
  v1::TrainResponse response;
  while (stream->Read(&response)) {
    if (response.has_progress()) call.progress.push_back(response.progress());
    if (response.has_result()) {
      call.has_result = true;
      call.result = response.result();
    }
  }
  call.status = stream->Finish();
  return call;
}

std::vector<v1::CompensateRequest> CompensateRequests(const v1::StreamHeader& header,
                                                      const std::vector<v1::SampleBatch>& batches) {
  std::vector<v1::CompensateRequest> out(1);
  *out[0].mutable_header() = header;
  for (const v1::SampleBatch& b : batches) *out.emplace_back().mutable_batch() = b;
  return out;
}

CompensateCall Compensate(v1::Compensation::Stub& stub,
                          const std::vector<v1::CompensateRequest>& requests,
                          const std::string& token) {
  CompensateCall call;
  grpc::ClientContext context;
  AddToken(context, token);
  auto stream = stub.Compensate(&context);
  for (const v1::CompensateRequest& r : requests) {
    if (!stream->Write(r)) break;
    v1::CompensateResponse response;
    if (!stream->Read(&response)) break;
    if (response.has_opened()) {
      call.has_opened = true;
      call.opened = response.opened();
    } else {
      call.batches.push_back(response.batch());
    }
  }
  stream->WritesDone();
  v1::CompensateResponse extra;
  while (stream->Read(&extra)) {
  }
  call.status = stream->Finish();
  return call;
}

std::vector<v1::EvaluateRequest> EvaluateRequests(const v1::StreamHeader& header,
                                                  const std::vector<v1::SampleBatch>& batches) {
  std::vector<v1::EvaluateRequest> out(1);
  *out[0].mutable_header() = header;
  for (const v1::SampleBatch& b : batches) *out.emplace_back().mutable_batch() = b;
  return out;
}

EvaluateCall Evaluate(v1::Compensation::Stub& stub,
                      const std::vector<v1::EvaluateRequest>& requests, const std::string& token) {
  EvaluateCall call;
  grpc::ClientContext context;
  AddToken(context, token);
  auto stream = stub.Evaluate(&context, &call.response);
  for (const v1::EvaluateRequest& r : requests) {
    if (!stream->Write(r)) break;
  }
  stream->WritesDone();
  call.status = stream->Finish();
  return call;
}

v1::StreamHeader Header(const std::string& serial) {
  v1::StreamHeader h;
  h.set_serial(serial);
  return h;
}

v1::StreamHeader Header(const std::string& serial, std::int64_t version) {
  v1::StreamHeader h = Header(serial);
  h.mutable_selector()->set_version(version);
  return h;
}

}  // namespace gyrocomp::testing
