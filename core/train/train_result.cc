#include "core/train/train_result.h"

namespace gyrocomp {

std::string_view StopReasonName(StopReason reason) {
  switch (reason) {
    case StopReason::kMaxEpochs:
      return "max_epochs";
    case StopReason::kGoal:
      return "goal";
    case StopReason::kMinGrad:
      return "min_grad";
    case StopReason::kValidation:
      return "validation";
    case StopReason::kMaxMu:
      return "max_mu";
    case StopReason::kClosedForm:
      return "closed_form";
  }
  return "unknown";
}

}  // namespace gyrocomp
