#ifndef GYROCOMP_SERVER_RPC_COMPENSATE_REACTOR_H_
#define GYROCOMP_SERVER_RPC_COMPENSATE_REACTOR_H_

#include <grpcpp/grpcpp.h>

#include <memory>

#include "gyrocomp/v1/compensation.pb.h"
#include "server/engine/compensation_session.h"
#include "server/rpc/service_context.h"
#include "server/rpc/stream_call.h"

namespace gyrocomp {

// One Compensate call: header, then one response per batch, in lock step
// (read, compensate, write, read ...), so at most one operation is in
// flight and no lock is needed. The response message is reused, so after
// the first batches the per-sample path does not allocate.
// Deletes itself in OnDone.
class CompensateReactor
    : public grpc::ServerBidiReactor<v1::CompensateRequest, v1::CompensateResponse> {
 public:
  CompensateReactor(grpc::CallbackServerContext* context, const ServiceContext& services);

  void OnReadDone(bool ok) override;
  void OnWriteDone(bool ok) override;
  void OnDone() override { delete this; }

 private:
  absl::Status HandleRequest();
  // Hands the session's drift alarm events to the engine's AlarmHub (and so
  // to WatchAlarms, the metrics) and logs them.
  void PublishAlarms();
  // Releases the stream slot and finishes the call with `status`.
  void End(const absl::Status& status);

  StreamCall call_;
  v1::CompensateRequest request_;
  v1::CompensateResponse response_;
  std::unique_ptr<CompensationSession> session_;
  std::string client_;       // ClientIdentity, for the open-streams list
  OpenStreams::Handle tap_;  // listed while the stream is open
  bool ended_ = false;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_RPC_COMPENSATE_REACTOR_H_
