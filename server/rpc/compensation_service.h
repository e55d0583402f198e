#ifndef GYROCOMP_SERVER_RPC_COMPENSATION_SERVICE_H_
#define GYROCOMP_SERVER_RPC_COMPENSATION_SERVICE_H_

#include "gyrocomp/v1/compensation.grpc.pb.h"
#include "server/rpc/service_context.h"

namespace gyrocomp {

// gyrocomp.v1.Compensation on the callback API: each call gets its own
// reactor (train_reactor.h, compensate_reactor.h, evaluate_reactor.h).
class CompensationService final : public v1::Compensation::CallbackService {
 public:
  explicit CompensationService(const ServiceContext& services) : services_(services) {}

  grpc::ServerBidiReactor<v1::TrainRequest, v1::TrainResponse>* Train(
      grpc::CallbackServerContext* context) override;
  grpc::ServerBidiReactor<v1::CompensateRequest, v1::CompensateResponse>* Compensate(
      grpc::CallbackServerContext* context) override;
  grpc::ServerReadReactor<v1::EvaluateRequest>* Evaluate(grpc::CallbackServerContext* context,
                                                         v1::EvaluateResponse* response) override;

 private:
  const ServiceContext services_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_RPC_COMPENSATION_SERVICE_H_
