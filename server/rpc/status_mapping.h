#ifndef GYROCOMP_SERVER_RPC_STATUS_MAPPING_H_
#define GYROCOMP_SERVER_RPC_STATUS_MAPPING_H_

#include <grpcpp/support/status.h>

#include "absl/status/status.h"

namespace gyrocomp {

// The one place an absl::Status becomes a grpc::Status. The canonical codes
// are the same in both; the message is kept verbatim.
grpc::Status ToGrpcStatus(const absl::Status& status);

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_RPC_STATUS_MAPPING_H_
