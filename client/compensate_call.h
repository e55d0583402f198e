#ifndef GYROCOMP_CLIENT_COMPENSATE_CALL_H_
#define GYROCOMP_CLIENT_COMPENSATE_CALL_H_

// Internal to gyrocomp_client: the gRPC state behind a CompensateStream.

#include <memory>
#include <optional>

#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "client/call_runner.h"
#include "client/compensate_stream.h"
#include "client/model_selector.h"
#include "gyrocomp/v1/compensation.grpc.pb.h"

namespace gyrocomp {

struct CompensateStream::Call {
  std::unique_ptr<grpc::ClientContext> context;
  std::unique_ptr<grpc::ClientReaderWriter<v1::CompensateRequest, v1::CompensateResponse>> rw;
  v1::CompensateRequest request;    // reused by the writing thread
  v1::CompensateResponse response;  // reused by the reading thread
  std::string address;              // the server target, set once the stream is open
  bool writes_done = false;         // writing thread only
  bool finished = false;            // reading side only: rw->Finish() was called
  absl::Status final_status;        // valid once finished
};

// Opens the Compensate call on `endpoint` with a context whose deadline is
// `deadline` (none for InfiniteFuture): sends the header and reads the
// StreamOpened answer into *info. The server's status when it refuses
// (NOT_FOUND for an unknown serial/version/alias, UNAVAILABLE, ...).
absl::StatusOr<std::unique_ptr<CompensateStream::Call>> OpenCompensateCall(
    const CallRunner& runner, Endpoint& endpoint, absl::Time deadline, const std::string& serial,
    const ModelSelector& selector, CompensateStreamInfo* info,
    const std::optional<ModelSelector>& shadow = std::nullopt);

}  // namespace gyrocomp

#endif  // GYROCOMP_CLIENT_COMPENSATE_CALL_H_
