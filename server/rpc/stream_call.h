#ifndef GYROCOMP_SERVER_RPC_STREAM_CALL_H_
#define GYROCOMP_SERVER_RPC_STREAM_CALL_H_

// The opening and closing that every streaming call (Train, Compensate,
// Evaluate) shares.

#include <grpcpp/server_context.h>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "server/engine/client_stream_quota.h"
#include "server/rpc/auth.h"
#include "server/rpc/service_context.h"
#include "server/rpc/status_mapping.h"

namespace gyrocomp {

// Admits a stream: the caller must hold `permission` (UNAUTHENTICATED /
// PERMISSION_DENIED otherwise), then gets one of its client's stream slots
// into *slot (RESOURCE_EXHAUSTED naming the client and the limit when it has
// all its streams open; AcquireStreamSlot). The caller on success; the
// status to end the stream with otherwise.
absl::StatusOr<Caller> AdmitStream(const ServiceContext& services,
                                   const grpc::ServerContextBase& context, Permission permission,
                                   ClientStreamQuota::Slot* slot);

// Ends a stream: releases its slot first, so the client may open its next
// stream as soon as it sees this one end, then finishes the call with
// `status` (ToGrpcStatus). `Reactor` is a gRPC server reactor.
template <typename Reactor>
void EndStream(Reactor& reactor, ClientStreamQuota::Slot& slot, const absl::Status& status) {
  slot.Release();
  reactor.Finish(ToGrpcStatus(status));
}

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_RPC_STREAM_CALL_H_
