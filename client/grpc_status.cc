#include "client/grpc_status.h"

#include <string>

#include "absl/strings/cord.h"

namespace gyrocomp {

absl::Status FromGrpcStatus(const grpc::Status& status) {
  if (status.ok()) return absl::OkStatus();
  const int raw = static_cast<int>(status.error_code());
  // Codes 1..16 are the canonical ones both libraries define; anything else
  // would be a broken peer.
  const absl::StatusCode code =
      (raw >= 1 && raw <= 16) ? static_cast<absl::StatusCode>(raw) : absl::StatusCode::kUnknown;
  absl::Status out(code, status.error_message());
  if (!status.error_details().empty()) {
    out.SetPayload("grpc.error_details", absl::Cord(status.error_details()));
  }
  return out;
}

}  // namespace gyrocomp
