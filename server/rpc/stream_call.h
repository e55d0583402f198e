#ifndef GYROCOMP_SERVER_RPC_STREAM_CALL_H_
#define GYROCOMP_SERVER_RPC_STREAM_CALL_H_

// The opening and closing that every streaming call (Train, Compensate,
// Evaluate) shares.

#include <grpcpp/server_context.h>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "server/engine/client_stream_quota.h"
#include "server/rpc/auth.h"
#include "server/rpc/server_metrics.h"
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

// What a Compensate or Evaluate call holds from its start to its end: the
// call's context, the server's services, its count in the open-streams
// gauge (from construction to destruction) and, once admitted, its client's
// stream slot (until End). Owned by the call's reactor; used from one
// reactor callback at a time.
class StreamCall {
 public:
  StreamCall(grpc::CallbackServerContext* context, const ServiceContext& services,
             ServerMetrics::Stream kind)
      : context_(context), services_(services), open_stream_(services.metrics, kind) {}

  grpc::CallbackServerContext& context() const { return *context_; }
  const ServiceContext& services() const { return services_; }

  // AdmitStream for this call, into its slot.
  absl::StatusOr<Caller> Admit(Permission permission) {
    return AdmitStream(services_, *context_, permission, &slot_);
  }
  // EndStream with this call's slot.
  template <typename Reactor>
  void End(Reactor& reactor, const absl::Status& status) {
    EndStream(reactor, slot_, status);
  }

 private:
  grpc::CallbackServerContext* const context_;
  const ServiceContext services_;
  const ServerMetrics::OpenStream open_stream_;
  ClientStreamQuota::Slot slot_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_RPC_STREAM_CALL_H_
