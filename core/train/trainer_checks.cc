#include "core/train/trainer_checks.h"

#include <cmath>

#include "absl/strings/str_cat.h"

namespace gyrocomp {

absl::Status OptionError(absl::string_view name, double value, absl::string_view requirement) {
  return absl::InvalidArgumentError(
      absl::StrCat(name, " is ", value, "; it must be ", requirement));
}

absl::Status CheckNonNegative(absl::string_view name, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) return OptionError(name, value, ">= 0");
  return absl::OkStatus();
}

absl::Status CheckEpochOptions(int epochs, int max_fail, double goal) {
  if (epochs < 0) return OptionError("epochs", epochs, ">= 0");
  if (max_fail < 1) return OptionError("max_fail", max_fail, ">= 1");
  return CheckNonNegative("goal", goal);
}

absl::Status CheckTrainerInputs(const Network& net, const Dataset& train,
                                const Dataset* validation) {
  if (net.num_outputs() != 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        "the trainers fit single-output networks; this one has ", net.num_outputs(), " outputs"));
  }
  if (absl::Status s = ValidateDatasetShape(train, net.num_inputs(), 1, "training set"); !s.ok()) {
    return s;
  }
  if (validation != nullptr) {
    return ValidateDatasetShape(*validation, net.num_inputs(), 0, "validation set");
  }
  return absl::OkStatus();
}

}  // namespace gyrocomp
