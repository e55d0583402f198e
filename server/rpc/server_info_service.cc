#include "server/rpc/server_info_service.h"

#include "registry/postgres_registry.h"
#include "server/rpc/status_mapping.h"
#include "version/version.h"

namespace gyrocomp {

grpc::ServerUnaryReactor* ServerInfoService::GetServerInfo(grpc::CallbackServerContext* context,
                                                           const v1::GetServerInfoRequest*,
                                                           v1::GetServerInfoResponse* response) {
  grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
  // Every role may read the registry: "any valid token".
  absl::StatusOr<Caller> caller = authorizer_->Check(*context, Permission::kReadRegistry);
  if (caller.ok()) {
    response->set_version(ProjectVersion());
    response->set_revision(GitRevision());
    response->set_build_type(BuildType());
    const absl::Duration since_epoch = started_at_ - absl::UnixEpoch();
    response->mutable_started_at()->set_seconds(absl::ToInt64Seconds(since_epoch));
    response->mutable_started_at()->set_nanos(static_cast<std::int32_t>(
        absl::ToInt64Nanoseconds(since_epoch - absl::Seconds(absl::ToInt64Seconds(since_epoch)))));
    response->set_registry_backend(IsPostgresLocation(registry_location_) ? "postgresql"
                                                                          : "sqlite");
  }
  reactor->Finish(ToGrpcStatus(caller.status()));
  return reactor;
}

}  // namespace gyrocomp
