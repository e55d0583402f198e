// Client::CheckHealth: the standard grpc.health.v1 Check.

#include "client/call_runner.h"
#include "client/client.h"
#include "client/grpc_status.h"
#include "grpc/health/v1/health.grpc.pb.h"

namespace gyrocomp {

absl::StatusOr<ServingStatus> Client::CheckHealth(const std::string& service) {
  grpc::health::v1::HealthCheckRequest request;
  request.set_service(service);
  grpc::health::v1::HealthCheckResponse response;
  const absl::Time deadline = absl::Now() + options_.call_deadline;
  absl::Status s = runner_->Idempotent(deadline, [&](Endpoint& endpoint) {
    response.Clear();
    std::unique_ptr<grpc::ClientContext> context = runner_->NewContext(deadline);
    return FromGrpcStatus(endpoint.health->Check(context.get(), request, &response));
  });
  if (!s.ok()) return s;
  switch (response.status()) {
    case grpc::health::v1::HealthCheckResponse::SERVING:
      return ServingStatus::kServing;
    case grpc::health::v1::HealthCheckResponse::NOT_SERVING:
      return ServingStatus::kNotServing;
    default:
      return ServingStatus::kUnknown;
  }
}

}  // namespace gyrocomp
