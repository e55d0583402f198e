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

// OK, or INVALID_ARGUMENT when the network has more than one output, the
// training set is empty or either set's shape does not match the network.
// `validation` may be null.
absl::Status CheckTrainerInputs(const Network& net, const Dataset& train,
                                const Dataset* validation);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_TRAINER_CHECKS_H_
