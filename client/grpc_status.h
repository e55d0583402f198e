#ifndef GYROCOMP_CLIENT_GRPC_STATUS_H_
#define GYROCOMP_CLIENT_GRPC_STATUS_H_

#include "absl/status/status.h"
#include "grpcpp/support/status.h"

namespace gyrocomp {

// The one place the client turns a gRPC status into an absl::Status. The
// code is kept (gRPC and absl share the numbering) and so is the server's
// message ("record 2, sample 118: intensity_v is NaN"); the binary error
// details, if any, travel as the payload "grpc.error_details". Statuses made
// by the gRPC library itself (unreachable server, deadline) carry its
// message, which the caller may prefix with the address.
absl::Status FromGrpcStatus(const grpc::Status& status);

}  // namespace gyrocomp

#endif  // GYROCOMP_CLIENT_GRPC_STATUS_H_
