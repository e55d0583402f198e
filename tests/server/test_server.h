#ifndef GYROCOMP_TESTS_SERVER_TEST_SERVER_H_
#define GYROCOMP_TESTS_SERVER_TEST_SERVER_H_

// Helpers for server tests: a temp directory, an in-process GyrocompServer
// on a free TCP loopback port, simulated records, and blocking client calls
// that collect what a stream returned.

#include <grpcpp/grpcpp.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/data/record.h"
#include "gyrocomp/v1/compensation.grpc.pb.h"
#include "gyrocomp/v1/registry.grpc.pb.h"
#include "proto/convert/sample_batch_proto.h"  // RecordsToBatches
#include "registry/model_registry.h"
#include "server/rpc/gyrocomp_server.h"
#include "server/rpc/server_options.h"
#include "tests/testutil/temp_dir.h"

namespace gyrocomp::testing {

// Writes a tokens file (lines "TOKEN ROLE NAME") with mode 0600, as the
// server requires.
void WriteTokensFile(const std::string& path, const std::string& text);

// Options for a test server in `dir`: 127.0.0.1:0, registry dir/registry.db,
// quiet logs, short shutdown grace.
ServerOptions TestOptions(const TempDir& dir);

// A running GyrocompServer; shut down in the destructor.
class TestServer {
 public:
  explicit TestServer(const ServerOptions& options);
  ~TestServer();

  bool ok() const { return server_ != nullptr; }
  const absl::Status& start_status() const { return start_status_; }
  int port() const { return server_->port(); }
  std::string address() const;
  GyrocompServer& server() { return *server_; }
  // A plaintext channel to the server.
  std::shared_ptr<grpc::Channel> Channel() const;

 private:
  absl::Status start_status_;
  std::unique_ptr<GyrocompServer> server_;
};

// `count` simulated start-up records of gyro `serial` (seeds seed, seed+1,
// ...), `duration_s` long at 1 s.
std::vector<Record> SimRecords(const std::string& serial, int count, std::uint64_t seed,
                               double duration_s = 600.0);

// Stores a random-weight model (sim/fixtures/models.h RandomModel({3}, 1,
// seed)) as the next version of `serial`; returns its number (0 after a
// test failure).
std::int64_t PutRandomModel(ModelRegistry& registry, const std::string& serial, std::uint64_t seed,
                            double sample_period_s = 1.0);

// A fast recipe for tests: "linear".
v1::TrainSpec LinearSpec(const std::string& serial);

// A recipe that trains for minutes (paper 3x5x1, many epochs and
// restarts, no early stop): for cancellation, queue and crash tests.
v1::TrainSpec SlowSpec(const std::string& serial);

struct TrainCall {
  grpc::Status status;
  std::vector<v1::TrainProgress> progress;
  bool has_result = false;
  v1::TrainResult result;
};
// Sends the spec (unless send_spec is false) and the batches, half-closes,
// collects everything. `token` is sent as a bearer token when not empty.
TrainCall Train(v1::Compensation::Stub& stub, const v1::TrainSpec& spec,
                const std::vector<v1::SampleBatch>& batches, const std::string& token = "",
                bool send_spec = true);
TrainCall Train(v1::Compensation::Stub& stub, const std::vector<v1::TrainRequest>& requests,
                const std::string& token = "");

struct CompensateCall {
  grpc::Status status;
  bool has_opened = false;
  v1::StreamOpened opened;
  std::vector<v1::CompensatedBatch> batches;
};
// Header then one batch at a time, reading each answer before the next.
CompensateCall Compensate(v1::Compensation::Stub& stub,
                          const std::vector<v1::CompensateRequest>& requests,
                          const std::string& token = "");
std::vector<v1::CompensateRequest> CompensateRequests(const v1::StreamHeader& header,
                                                      const std::vector<v1::SampleBatch>& batches);

struct EvaluateCall {
  grpc::Status status;
  v1::EvaluateResponse response;
};
EvaluateCall Evaluate(v1::Compensation::Stub& stub,
                      const std::vector<v1::EvaluateRequest>& requests,
                      const std::string& token = "");
std::vector<v1::EvaluateRequest> EvaluateRequests(const v1::StreamHeader& header,
                                                  const std::vector<v1::SampleBatch>& batches);

v1::StreamHeader Header(const std::string& serial);  // default selector
v1::StreamHeader Header(const std::string& serial, std::int64_t version);

// Adds "authorization: Bearer <token>" when token is not empty.
void AddToken(grpc::ClientContext& context, const std::string& token);

}  // namespace gyrocomp::testing

#endif  // GYROCOMP_TESTS_SERVER_TEST_SERVER_H_
