gyrocomp_library(gyrocomp_experiments DEPS gyrocomp_core gyrocomp_sim absl::status absl::statusor)
