gyrocomp_library(gyrocomp_metrics DEPS absl::status absl::statusor)
