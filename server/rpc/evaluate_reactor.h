#ifndef GYROCOMP_SERVER_RPC_EVALUATE_REACTOR_H_
#define GYROCOMP_SERVER_RPC_EVALUATE_REACTOR_H_

#include <grpcpp/grpcpp.h>

#include "gyrocomp/v1/compensation.pb.h"
#include "server/engine/engine.h"
#include "server/engine/record_assembler.h"
#include "server/rpc/service_context.h"
#include "server/rpc/stream_call.h"

namespace gyrocomp {

// One Evaluate call: the header picks the model (resolved at once, so an
// unknown serial fails before any data is sent), the batches become
// records, and the half-close has them scored on the engine's evaluation
// pool, whose worker finishes the call. Deletes itself in OnDone.
class EvaluateReactor : public grpc::ServerReadReactor<v1::EvaluateRequest> {
 public:
  EvaluateReactor(grpc::CallbackServerContext* context, const ServiceContext& services,
                  v1::EvaluateResponse* response);

  void OnReadDone(bool ok) override;
  void OnDone() override { delete this; }

 private:
  absl::Status HandleRequest();
  absl::Status StartScoring();
  // Releases the stream slot and finishes the call with `status`.
  void End(const absl::Status& status);

  StreamCall call_;
  v1::EvaluateResponse* const response_;
  v1::EvaluateRequest request_;
  bool have_header_ = false;
  std::string serial_;
  ResolvedModel model_;
  double scale_factor_hz_per_deg_per_h_ = 0.0;  // the gyro's; 0 when none
  RecordAssembler assembler_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_RPC_EVALUATE_REACTOR_H_
