#ifndef GYROCOMP_CORE_TRAIN_TRAINER_CHECKS_H_
#define GYROCOMP_CORE_TRAIN_TRAINER_CHECKS_H_

#include "absl/status/status.h"
#include "absl/strings/string_view.h"
#include "core/nn/network.h"
#include "core/train/dataset.h"

namespace gyrocomp {

// Input checks shared by the trainers.

// INVALID_ARGUMENT "<name> is <value>; it must be <requirement>".
absl::Status OptionError(absl::string_view name, double value, absl::string_view requirement);

// OK when value >= 0 and finite, else OptionError(name, value, ">= 0").
absl::Status CheckNonNegative(absl::string_view name, double value);

// The checks of the options both iterative trainers have, in this order:
// epochs >= 0, max_fail >= 1, goal >= 0 and finite. OK or OptionError.
absl::Status CheckEpochOptions(int epochs, int max_fail, double goal);

// OK, or INVALID_ARGUMENT when the network has more than one output, the
// training set is empty or either set's shape does not match the network.
// `validation` may be null.
absl::Status CheckTrainerInputs(const Network& net, const Dataset& train,
                                const Dataset* validation);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_TRAINER_CHECKS_H_
