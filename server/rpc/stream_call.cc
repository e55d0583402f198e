#include "server/rpc/stream_call.h"

#include <utility>

#include "server/rpc/client_identity.h"

namespace gyrocomp {

absl::StatusOr<Caller> AdmitStream(const ServiceContext& services,
                                   const grpc::ServerContextBase& context, Permission permission,
                                   ClientStreamQuota::Slot* slot) {
  absl::StatusOr<Caller> caller = services.authorizer->Check(context, permission);
  if (!caller.ok()) return caller.status();
  absl::StatusOr<ClientStreamQuota::Slot> acquired = AcquireStreamSlot(services, context, *caller);
  if (!acquired.ok()) return acquired.status();
  *slot = *std::move(acquired);
  return caller;
}

}  // namespace gyrocomp
