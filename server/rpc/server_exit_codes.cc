#include "server/rpc/server_exit_codes.h"

#include "absl/strings/cord.h"

namespace gyrocomp {
namespace {

constexpr const char* kStagePayload = "type.gyrocomp.dev/start-stage";

}  // namespace

absl::Status WithStartStage(absl::Status status, StartStage stage) {
  const char digit = static_cast<char>('0' + static_cast<int>(stage));
  status.SetPayload(kStagePayload, absl::Cord(std::string(1, digit)));
  return status;
}

ServerExitCode ServerExitCodeFor(const absl::Status& status) {
  if (status.ok()) return kServerExitOk;
  const auto stage = status.GetPayload(kStagePayload);  // absl::optional<absl::Cord>
  if (!stage.has_value()) return kServerExitInternal;
  switch (std::string(*stage)[0] - '0') {
    case static_cast<int>(StartStage::kConfig):
      return kServerExitConfig;
    case static_cast<int>(StartStage::kListen):
      return kServerExitListen;
    case static_cast<int>(StartStage::kRegistry):
      return kServerExitRegistry;
    default:
      return kServerExitInternal;
  }
}

}  // namespace gyrocomp
