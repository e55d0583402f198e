#ifndef GYROCOMP_SERVER_RPC_CLIENT_IDENTITY_H_
#define GYROCOMP_SERVER_RPC_CLIENT_IDENTITY_H_

#include <grpcpp/server_context.h>

#include <string>

#include "server/engine/client_stream_quota.h"
#include "server/rpc/auth.h"
#include "server/rpc/service_context.h"

namespace gyrocomp {

// Who a call counts against for per-client limits (ClientStreamQuota),
// most specific first:
//   token "NAME"          when the server has a tokens file: the caller's
//                         token name, whatever address or connection it
//                         comes from (a fleet sharing one token shares the
//                         limit; give each computer its own token);
//   certificate "CN"      else, under mutual TLS, the client certificate's
//                         common name;
//   peer ipv4:127.0.0.1   else the peer's address without its port, so
//                         one host's connections count together.
// Never contains the token itself.
std::string ClientIdentity(const grpc::ServerContextBase& context, const Caller& caller,
                           bool authenticated);

// A stream slot of the calling client (ClientIdentity) from
// services.stream_quota; RESOURCE_EXHAUSTED naming the client and the limit
// when it has all its streams open.
absl::StatusOr<ClientStreamQuota::Slot> AcquireStreamSlot(const ServiceContext& services,
                                                          const grpc::ServerContextBase& context,
                                                          const Caller& caller);

// "ipv4:10.0.0.7:51234" -> "ipv4:10.0.0.7", "ipv6:[::1]:4000" ->
// "ipv6:[::1]"; anything without a port is returned as it is.
std::string PeerHost(const std::string& peer);

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_RPC_CLIENT_IDENTITY_H_
