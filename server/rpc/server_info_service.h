#ifndef GYROCOMP_SERVER_RPC_SERVER_INFO_SERVICE_H_
#define GYROCOMP_SERVER_RPC_SERVER_INFO_SERVICE_H_

#include <string>

#include "absl/time/time.h"
#include "gyrocomp/v1/server_info.grpc.pb.h"
#include "server/rpc/auth.h"

namespace gyrocomp {

// gyrocomp.v1.ServerInfo: the version (version/version.h), start time and
// registry backend of this server. Any role may ask; with a tokens file a
// valid token is needed (UNAUTHENTICATED otherwise).
//
// Thread-safe (immutable).
class ServerInfoService final : public v1::ServerInfo::CallbackService {
 public:
  // REQUIRES: authorizer outlives every call.
  ServerInfoService(const Authorizer* authorizer, std::string registry_location,
                    absl::Time started_at)
      : authorizer_(authorizer),
        registry_location_(std::move(registry_location)),
        started_at_(started_at) {}

  grpc::ServerUnaryReactor* GetServerInfo(grpc::CallbackServerContext* context,
                                          const v1::GetServerInfoRequest* request,
                                          v1::GetServerInfoResponse* response) override;

 private:
  const Authorizer* const authorizer_;
  const std::string registry_location_;
  const absl::Time started_at_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_RPC_SERVER_INFO_SERVICE_H_
