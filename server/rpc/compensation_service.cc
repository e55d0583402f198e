#include "server/rpc/compensation_service.h"

#include "server/rpc/compensate_reactor.h"
#include "server/rpc/evaluate_reactor.h"
#include "server/rpc/train_reactor.h"

namespace gyrocomp {

// Each reactor deletes itself when gRPC is done with it.
grpc::ServerBidiReactor<v1::TrainRequest, v1::TrainResponse>* CompensationService::Train(
    grpc::CallbackServerContext* context) {
  return new TrainReactor(context, services_);
}

grpc::ServerBidiReactor<v1::CompensateRequest, v1::CompensateResponse>*
CompensationService::Compensate(grpc::CallbackServerContext* context) {
  return new CompensateReactor(context, services_);
}

grpc::ServerReadReactor<v1::EvaluateRequest>* CompensationService::Evaluate(
    grpc::CallbackServerContext* context, v1::EvaluateResponse* response) {
  return new EvaluateReactor(context, services_, response);
}

}  // namespace gyrocomp
